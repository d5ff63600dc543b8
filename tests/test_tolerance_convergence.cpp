// Accuracy is a dial that works (numerics.md "Tolerances and counters"): every absolute tolerance
// is rtol times a scale, so on a short stage that ends at a fixed strain the error against a tight
// reference falls as rtol tightens, and the work grows with it. With fixed absolute parts the step
// count stayed flat (646-700 steps from rtol 1e-4 to 1e-12) and the end state did not converge.
#include <gtest/gtest.h>

#include <cmath>

#include "UserCaseRun.hpp"

namespace shearjam {
namespace {

struct StageAtRtol {
  std::vector<Real> finalState;
  long steps = 0;
};

// One stage of stress +1 to strain 1e-4 from the default case's configuration at phi = 0.86 (above
// isotropic jamming: the relaxed minimum-overlap state, a loaded contact network with Z ~ 4.3; below
// it the contact-free start has no contact within so short a strain), mu = inf, N = 64. It ends at
// the strain limit, before the state jams at strain 1.7e-4, so every tolerance ends at the same
// strain.
StageAtRtol runAt(const char* rtol) {
  testing::UserCaseRun user({"system.area_fraction=0.86", "protocol.stage=1", "protocol.max_strain=1e-4",
                             std::string("integrator.rtol=") + rtol});
  const ProtocolResult r = user.run();
  EXPECT_EQ(r.stages.at(0).end, StageEnd::StrainLimit) << "rtol " << rtol;
  return {r.finalState, r.counters.steps};
}

// The largest difference of the particle centres (in a) between two end states.
Real positionError(const std::vector<Real>& a, const std::vector<Real>& b, Index particles) {
  Real worst = 0;
  for (Index i = 0; i < particles; ++i)
    for (Index c = 0; c < 2; ++c) worst = std::max(worst, std::abs(a[3 * i + c] - b[3 * i + c]));
  return worst;
}

TEST(ToleranceConvergence, ErrorFallsAndWorkGrowsAsRtolTightens) {
  const StageAtRtol reference = runAt("1e-10");
  const Index particles = 64;
  std::vector<Real> errors;
  std::vector<long> steps;
  for (const char* rtol : {"1e-4", "1e-6", "1e-8"}) {
    const StageAtRtol r = runAt(rtol);
    ASSERT_EQ(r.finalState.size(), reference.finalState.size()) << rtol;
    errors.push_back(positionError(r.finalState, reference.finalState, particles));
    steps.push_back(r.steps);
    std::printf("rtol %s: %ld steps, largest centre error %.3e a\n", rtol, r.steps, errors.back());
  }
  steps.push_back(reference.steps);
  std::printf("rtol 1e-10: %ld steps\n", reference.steps);
  EXPECT_GT(errors[0], 0.0);
  EXPECT_LE(errors[2], errors[0] / 100) << "four decades of rtol bought less than two of accuracy";
  for (std::size_t k = 1; k < steps.size(); ++k) EXPECT_GT(steps[k], steps[k - 1]) << "step counts must grow";
}

}  // namespace
}  // namespace shearjam
