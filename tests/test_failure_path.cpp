// Failures stay contained: an evaluation that fails (here: two discs on the same spot, whose
// contact normal is 0/0) throws a RecoverableError every time it is asked, never hands out a
// half-written evaluation, and the protocol turns it into a NumericalError for the run's failure
// path. These run under the sanitizers in CI, where the stale evaluation read freed or empty
// vectors (a segfault with coincident particles).
#include <gtest/gtest.h>

#include "TestScenes.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

struct CoincidentPair {
  Scene scene = withAllEffects(bidisperseScene(16, 0.5));
  std::vector<Vec2> x;
  CoincidentPair() {
    scene.skin = 0.3;
    for (int i = 0; i < 16; ++i) x.push_back({(0.5 + i % 4) * scene.lx / 4, (0.5 + i / 4) * scene.ly / 4});
    x[5] = x[6];
  }
};

TEST(FailurePath, FailedEvaluationThrowsAgainInsteadOfReturningAStaleOne) {
  CoincidentPair c;
  StressControlledModel model(c.scene);
  const std::vector<Real> y = model.makeState(c.x, std::vector<Real>(16, 0.0), 0);
  model.setImposedStress(1);
  for (int attempt = 0; attempt < 3; ++attempt) EXPECT_THROW(model.evaluate(y.data()), RecoverableError) << attempt;
  // A good state evaluates afterwards, and the bad one still fails.
  std::vector<Real> good = y;
  good[model.layout().x(6)] += 3;
  const Evaluation& e = model.evaluate(good.data());
  EXPECT_TRUE(e.rates.allFinite());
  EXPECT_THROW(model.evaluate(y.data()), RecoverableError);
}

TEST(FailurePath, ProtocolReportsAFailingStartAsNumericalError) {
  CoincidentPair c;
  StressControlledModel model(c.scene);
  StagePlan plan;
  plan.stresses = {1};
  ShearProtocol protocol(model, integrate::IntegratorSettings{}, plan);
  EXPECT_THROW(protocol.run(model.makeState(c.x, std::vector<Real>(16, 0.0), 0)), NumericalError);
  // The position is still the starting one, for the diagnostic.
  EXPECT_EQ(protocol.position().time, 0);
  EXPECT_EQ(protocol.position().steps, 0);
}

}  // namespace
}  // namespace shearjam
