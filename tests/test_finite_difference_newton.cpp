// FiniteDifferenceNewton, the dense verification route for the Newton solves: its Jacobian against
// an analytic one (Robertson's kinetics), CVODE through it reaching the known solution, the model's
// sparse Newton matrix against it where that matrix neglects nothing (no lubrication), and the
// refusal of systems too large for a dense matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shearjam/core/Errors.hpp"
#include "shearjam/integrate/FiniteDifferenceNewton.hpp"
#include "shearjam/integrate/Stepper.hpp"
#include "TestScenes.hpp"

namespace {

using namespace shearjam;
using integrate::FiniteDifferenceNewton;

// Robertson's stiff kinetics without a Newton matrix of its own: only the wrapper can solve it.
class Robertson : public integrate::OdeSystem {
 public:
  Index size() const override { return 3; }
  void rhs(Real, const Real* y, Real* ydot) override {
    ydot[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
    ydot[2] = 3e7 * y[1] * y[1];
    ydot[1] = -ydot[0] - ydot[2];
  }
  bool newtonSetup(Real, const Real*, Real, bool) override { ADD_FAILURE() << "the wrapper must not forward"; return true; }
  void newtonSolve(Real*) override { ADD_FAILURE() << "the wrapper must not forward"; }
  void errorWeights(const Real* y, Real rtol, Real* w) const override {
    const Real atol[3] = {1e-12, 1e-18, 1e-10};
    for (int i = 0; i < 3; ++i) w[i] = 1 / (rtol * std::abs(y[i]) + atol[i]);
  }
};

// A system of n unknowns that does nothing (for the size limit).
class Idle : public integrate::OdeSystem {
 public:
  explicit Idle(Index n) : n_(n) {}
  Index size() const override { return n_; }
  void rhs(Real, const Real*, Real* ydot) override { std::fill(ydot, ydot + n_, 0.0); }
  bool newtonSetup(Real, const Real*, Real, bool) override { return true; }
  void newtonSolve(Real*) override {}
  void errorWeights(const Real*, Real, Real* w) const override { std::fill(w, w + n_, 1.0); }

 private:
  Index n_;
};

TEST(FiniteDifferenceNewton, JacobianMatchesTheAnalyticOne) {
  Robertson ode;
  FiniteDifferenceNewton fd(ode);
  const Real y[3] = {0.7, 2e-5, 0.3};
  fd.newtonSetup(0, y, 0.1, false);
  const Real J[3][3] = {{-0.04, 1e4 * y[2], 1e4 * y[1]},
                        {0.04, -1e4 * y[2] - 6e7 * y[1], -1e4 * y[1]},
                        {0, 6e7 * y[1], 0}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(fd.jacobian()(r, c), J[r][c], 1e-6 * (1 + std::abs(J[r][c]))) << r << c;
  // The solve inverts I - gamma J.
  Eigen::Vector3d b(1, -2, 0.5);
  Eigen::Vector3d x = b;
  fd.newtonSolve(x.data());
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) -= 0.1 * J[r][c];
  EXPECT_LT((M * x - b).norm(), 1e-6 * b.norm());
}

TEST(FiniteDifferenceNewton, CvodeThroughItReachesRobertsonsReference) {
  Robertson ode;
  integrate::IntegratorSettings s;
  s.rtol = 1e-6;
  s.newtonMatrix = integrate::NewtonMatrix::FiniteDifference;
  const auto stepper = integrate::makeStepper(ode, s);
  const Real y0[3] = {1, 0, 0};
  stepper->initialize(0, y0);
  while (stepper->step(40.0).status != integrate::StepStatus::StopTime) {}
  const Real* y = stepper->state();
  // Hairer & Wanner's reference at t = 40, as in CvodeIntegratorTest.RobertsonWithKlu.
  EXPECT_NEAR(y[0], 0.7158271, 1e-3 * 0.7158271);
  EXPECT_NEAR(y[1], 9.185535e-6, 1e-3 * 9.185535e-6);
  EXPECT_NEAR(y[2], 0.2841637, 1e-3 * 0.2841637);
  EXPECT_GT(stepper->counters().jacobian_evals, 0);
}

// Without lubrication R is the constant drag and sigma_P the solvent's, so the model's Newton matrix
// neglects nothing (NewtonSystem.hpp): its solve must equal the dense finite-difference one.
TEST(FiniteDifferenceNewton, AgreesWithTheModelsNewtonMatrixWithoutLubrication) {
  Scene scene = shearjam::testing::bidisperseScene(24, 0.84, 3);
  scene = shearjam::testing::withUserEffects(std::move(scene), {"effects.lubrication=off", "effects.friction=inf"});
  StressControlledModel model(scene);
  const auto x = shearjam::testing::partiallyRelaxed(scene, shearjam::testing::randomPositions(scene, 3), 0.05);
  std::vector<Real> y = model.makeState(x, std::vector<Real>(x.size(), 0.0), 0.0);
  model.setImposedStress(1);
  const Index n = model.size();
  // Load the springs of the touching pairs, so that their rows and force blocks are not trivial.
  for (Index k = 3 * static_cast<Index>(x.size()); k < n - 1; ++k) y[k] = 1e-3 * ((k % 7) - 3);
  FiniteDifferenceNewton fd(model);
  const Real gamma = 0.05;
  std::vector<Real> b(n), bModel, bFd;
  for (Index k = 0; k < n; ++k) b[k] = std::sin(1.0 + k);
  bModel = bFd = b;
  model.newtonSetup(0, y.data(), gamma, false);
  model.newtonSolve(bModel.data());
  fd.newtonSetup(0, y.data(), gamma, false);
  fd.newtonSolve(bFd.data());
  Real diff = 0, size = 0;
  for (Index k = 0; k < n; ++k) {
    diff = std::max(diff, std::abs(bModel[k] - bFd[k]));
    size = std::max(size, std::abs(bFd[k]));
  }
  EXPECT_LT(diff, 1e-5 * size) << "largest difference " << diff << " of " << size;
}

TEST(FiniteDifferenceNewton, RefusesSystemsTooLargeForADenseMatrix) {
  Idle big(FiniteDifferenceNewton::kMaxUnknowns + 1);
  integrate::IntegratorSettings s;
  s.newtonMatrix = integrate::NewtonMatrix::FiniteDifference;
  try {
    (void)integrate::makeStepper(big, s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("newton_matrix"), std::string::npos) << e.what();
  }
}

}  // namespace
