#include "shearjam/run/ProgressReporter.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "shearjam/protocol/StageOutcome.hpp"

namespace shearjam::app {

ProgressReporter::ProgressReporter(Real maxStageStrain, int stages)
    : maxStageStrain_(maxStageStrain),
      stages_(stages),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(Clock::now()),
      stageStart_(start_),
      lastPrint_(start_) {}

ProgressReporter::~ProgressReporter() {
  if (lineOpen_) std::fputc('\n', stderr);
}

void ProgressReporter::onStep(int stage, Real, Real stageStrain, Real shearRate, long steps, const StageWork& work) {
  const auto now = Clock::now();
  const double sinceLast = std::chrono::duration<double>(now - lastPrint_).count();
  if (sinceLast < (terminal_ ? 0.25 : 5.0)) return;
  lastPrint_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double stageWall = std::chrono::duration<double>(now - stageStart_).count();
  // Time to the strain limit at the stage's average strain rate so far (an upper bound when the
  // suspension is jamming: it then stops well before the limit).
  const double done = std::abs(stageStrain) / maxStageStrain_;
  char eta[32] = "?";
  if (done > 1e-6) std::snprintf(eta, sizeof eta, "%.0fs", stageWall * (1 - done) / done);
  std::fprintf(stderr,
               "%sstage %d/%d  strain %+.5f  shear rate %9.3e  steps %7ld  events %7ld (%.2f steps/event)  wall %6.0fs  "
               "to strain limit <= %s%s",
               terminal_ ? "\r" : "", stage + 1, stages_, stageStrain, shearRate, steps, work.events(),
               work.stepsPerEvent(), wall, eta, terminal_ ? "   " : "\n");
  lineOpen_ = terminal_;
  std::fflush(stderr);
}

void ProgressReporter::onStageEnd(const Sample& s, const StageResult& r) {
  if (lineOpen_) std::fputc('\n', stderr);
  lineOpen_ = false;
  const StageOutcome o = stageOutcome(r);
  const char* how = o == StageOutcome::Jammed        ? "jammed"
                    : o == StageOutcome::AtRest      ? "came to rest"
                    : o == StageOutcome::StrainLimit ? "reached the strain limit"
                                                     : "reached the time limit";
  // Z_min as summary.json reports it: over samples at a fixed strain interval.
  std::string zmin;
  if (zmin_) {
    char text[64];
    std::snprintf(text, sizeof text, " (min %.3f, every %g of strain)", zmin_->stage(s.stage).Zmin, zmin_->interval());
    zmin = text;
  }
  std::fprintf(stderr,
               "stage with stress %+g %s: strain %+.6f, Z %.3f%s, sigma_xy/P %.3f, %ld steps, %ld contact events "
               "(%.2f steps/event)\n",
               r.stress, how, r.strain, r.Z, zmin.c_str(), r.sigmaXYoverP, r.steps, r.work.events(),
               r.work.stepsPerEvent());
  stageStart_ = Clock::now();
}

}  // namespace shearjam::app
