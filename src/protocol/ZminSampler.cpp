#include "shearjam/protocol/ZminSampler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shearjam {

std::vector<ParameterDecl> zminSamplerParameters() {
  // At least 1e-6: with protocol.max_strain at most 1e6 the multiples stay far inside a long.
  return {realParameter("output", "zmin_strain_interval", "", "0.01", 1e-6, 10,
                        "Z_min of a stage: the minimum of Z at its start, at every multiple of this much "
                        "strain of the stage and at its end (independent of the step density; model.md §6)")};
}

CurrentZ currentZOf(StressControlledModel& model, const ShearProtocol& protocol) {
  return [&model, &protocol] { return contactNumber(model.evaluate(protocol.position().state.data())).Z; };
}

ZminSampler::ZminSampler(CurrentZ currentZ, Real interval, ZminSamplerPosition from)
    : currentZ_(std::move(currentZ)), interval_(interval), position_(std::move(from)) {
  if (!(interval_ > 0)) throw std::invalid_argument("ZminSampler: the strain interval must be positive");
}

void ZminSampler::add(Real Z) {
  ZminStage& r = position_.running;
  r.Zmin = r.samples == 0 ? Z : std::min(r.Zmin, Z);
  ++r.samples;
}

void ZminSampler::onSample(const Sample& s) {
  // A stage's first sample is its start state (strain 0, the first multiple); the protocol's later
  // samples are taken by step count or strain since the last one, and are not used.
  if (s.stage == position_.stage) return;
  position_.stage = s.stage;
  position_.running = {};
  position_.nextMultiple = 1;
  add(s.count.Z);
}

void ZminSampler::onStep(int stage, Real, Real stageStrain, Real, long, const StageWork&) {
  sampledThisStep_ = false;
  if (stage != position_.stage) return;
  const Real reached = std::abs(stageStrain) / interval_;
  if (reached < static_cast<Real>(position_.nextMultiple)) return;
  add(currentZ_());
  sampledThisStep_ = true;
  position_.nextMultiple = std::max(position_.nextMultiple + 1, static_cast<long>(std::floor(reached)) + 1);
}

void ZminSampler::onStageEnd(const Sample& s, const StageResult&) {
  if (!sampledThisStep_) add(s.count.Z);
  sampledThisStep_ = false;
  position_.finished.push_back(position_.running);
  position_.running = {};
}

ZminStage ZminSampler::stage(int s) const {
  if (s >= 0 && s < static_cast<int>(position_.finished.size())) return position_.finished[s];
  if (s == position_.stage) return position_.running;
  return {};
}

}  // namespace shearjam
