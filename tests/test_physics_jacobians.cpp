// Analytic derivatives against central finite differences (architecture.md: "every analytic
// derivative has a finite-difference test"): the contact laws' Jacobians, the model's whole contact
// force vector as a function of the state, the blocks of the assembled Newton matrix, and the
// Newton solve against a finite-difference Jacobian of the right-hand side.
//
// Finite-difference steps and errors. Central differences with step h have truncation error
// ~h^2 |f'''| / 6 and round-off ~eps |f| / h. The contact forces are ~k_n d ~ 1..10 with third
// derivatives ~k_n / r^2 ~ 25, the Jacobians ~k_n = 100: with h = 1e-6 both errors are below 1e-9
// relative, far inside the 1e-6 asked for, and no step crosses a contact onset as long as every
// listed gap stays further than 1e-4 from zero (checked).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <functional>
#include <ostream>
#include <random>

#include "TestScenes.hpp"
#include "shearjam/dynamics/NewtonSystem.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/physics/Repulsion.hpp"

namespace shearjam {
namespace {

constexpr Real kStep = 1e-6;
constexpr Real kFdTolerance = 1e-6;  // relative (Frobenius norm), as the brief asks

Real relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

// --- The pair laws.

struct ContactCase {
  Real ai, aj, overlap, angle, s;
};
const ContactCase kContacts[] = {{1, 1, 0.02, 0.3, 0.01},    {1, 1.4, 0.005, 1.9, -0.02},
                                 {1.4, 1, 0.04, 3.5, 0.003}, {1.4, 1.4, 0.01, 5.2, -0.007},
                                 {1, 1.4, 0.2, 0.0, 0.05},   {1, 1, 0.001, M_PI / 2, 0.001}};

template <class F>
Eigen::Matrix2d fdInSeparation(Vec2 r, Real ai, Real aj, F force) {
  Eigen::Matrix2d J;
  for (int c = 0; c < 2; ++c) {
    Vec2 dr{c == 0 ? kStep : 0, c == 1 ? kStep : 0};
    const Vec2 fp = force(testing::pairWithSeparation(r + dr, ai, aj));
    const Vec2 fm = force(testing::pairWithSeparation(r - dr, ai, aj));
    J(0, c) = (fp.x - fm.x) / (2 * kStep);
    J(1, c) = (fp.y - fm.y) / (2 * kStep);
  }
  return J;
}

TEST(PairJacobians, NormalContactForceJacobian) {
  const NormalContact contact(NormalContactParameters{});  // a user's k_n
  for (const ContactCase& k : kContacts) {
    const Vec2 r = (k.ai + k.aj - k.overlap) * Vec2{std::cos(k.angle), std::sin(k.angle)};
    const Eigen::Matrix2d J = contact.forceJacobian(testing::pairWithSeparation(r, k.ai, k.aj));
    const Eigen::Matrix2d Jfd =
        fdInSeparation(r, k.ai, k.aj, [&](const PairGeometry& g) { return contact.forceOnI(g); });
    EXPECT_LT(relativeError(J, Jfd), kFdTolerance) << "J\n" << J << "\nfd\n" << Jfd;
  }
  // Out of contact the force and its Jacobian vanish.
  const PairGeometry apart = testing::pairWithSeparation({2.1, 0.3}, 1, 1);
  EXPECT_EQ(contact.forceJacobian(apart).norm(), 0.0);
}

// Without and with the engagement ramp F_t = k_t s min(1, d / d_e) (TangentialSpringParameters::
// engagementOverlap; d_e = 0.05 puts every case but the 0.2 overlap on the ramp, none at its kink).
TEST(PairJacobians, TangentialSpringJacobianAndSpringDerivative) {
  for (Real de : {0.0, 0.05}) {
    // k_t = 50 and d_e are inputs of this law check, which holds for any; d_e is varied on purpose.
    const TangentialSpring spring(
        TangentialSpringParameters{50, std::numeric_limits<Real>::infinity(), 1e-3, de});
    for (const ContactCase& k : kContacts) {
      const Vec2 r = (k.ai + k.aj - k.overlap) * Vec2{std::cos(k.angle), std::sin(k.angle)};
      const PairGeometry g = testing::pairWithSeparation(r, k.ai, k.aj);
      const std::string what = "d_e " + std::to_string(de) + " overlap " + std::to_string(k.overlap);
      const Eigen::Matrix2d J = spring.forceJacobian(g, k.s);
      const Eigen::Matrix2d Jfd = fdInSeparation(r, k.ai, k.aj, [&](const PairGeometry& q) {
        const PairVector f = spring.force(q, k.s);
        return Vec2{f(0), f(1)};
      });
      EXPECT_LT(relativeError(J, Jfd), kFdTolerance) << what << "\nJ\n" << J << "\nfd\n" << Jfd;
      // The force on j is the opposite of the force on i. The torques a k_t s e(d) depend on r_ij
      // only through the ramp: dT_a/dr = a (k_t s / d_e) dd/dr = -a (k_t s / d_e) n^T on the ramp.
      const bool onRamp = de > 0 && k.overlap < de;
      const Vec2 dTdr = onRamp ? (-50 * k.s / de) * g.n : Vec2{};
      for (int c = 0; c < 2; ++c) {
        const Vec2 dr{c == 0 ? kStep : 0, c == 1 ? kStep : 0};
        const PairVector fp = spring.force(testing::pairWithSeparation(r + dr, k.ai, k.aj), k.s);
        const PairVector fm = spring.force(testing::pairWithSeparation(r - dr, k.ai, k.aj), k.s);
        const PairVector d = (fp - fm) / (2 * kStep);
        const Real expected = c == 0 ? dTdr.x : dTdr.y;
        EXPECT_NEAR(d(2), k.ai * expected, 1e-6 * std::max<Real>(1, std::abs(expected))) << what;
        EXPECT_NEAR(d(5), k.aj * expected, 1e-6 * std::max<Real>(1, std::abs(expected))) << what;
        EXPECT_NEAR(d(3), -d(0), 1e-9) << what;
        EXPECT_NEAR(d(4), -d(1), 1e-9) << what;
      }
      const PairVector dfds = spring.forceDerivative(g);
      const PairVector dfdsFd = (spring.force(g, k.s + kStep) - spring.force(g, k.s - kStep)) / (2 * kStep);
      EXPECT_LT((dfds - dfdsFd).norm() / dfds.norm(), kFdTolerance) << what;
    }
  }
}

// --- The model as a function of its state.

// A small dense frozen configuration with contacts, friction (mu = infinity) and, optionally,
// lubrication; at least one contact across the sheared boundary; no listed gap within 1e-4 of 0.
struct Frozen {
  std::unique_ptr<StressControlledModel> model;
  std::vector<Real> y;
};

// The sliding half of makeFrozen's finite-mu configuration. Returns false unless at least one
// sliding slot rides the cone (ds/dt = +-cone rate), one follows v_t and one sticks.
bool putEveryOtherContactSliding(Frozen& f) {
  StressControlledModel& model = *f.model;
  const Evaluation e = model.evaluate(f.y.data());
  const auto& slotOf = model.springSlots().slotOf();
  std::vector<Index> sliding;
  int onCone = 0, followingVt = 0, contacts = 0;
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    if (slotOf[k] < 0 || e.pairs[k].gap >= 0 || contacts++ % 2 == 0) continue;
    const Real s = f.y[model.layout().spring(slotOf[k])];
    const Real excess = (s >= 0 ? 1 : -1) * e.slidingVelocity[k] - e.coneRate[k];
    if (std::abs(excess) < 1e-3 * (std::abs(e.slidingVelocity[k]) + std::abs(e.coneRate[k]))) continue;
    sliding.push_back(slotOf[k]);
    (excess > 0 ? onCone : followingVt)++;
  }
  const int sticking = contacts - static_cast<int>(sliding.size());
  if (onCone == 0 || followingVt == 0 || sticking == 0) return false;
  std::vector<StressControlledModel::SpringRecord> records = model.springRecords(f.y.data());
  for (auto& r : records) {
    const auto it = std::lower_bound(model.pairList().pairs().begin(), model.pairList().pairs().end(), r.pair);
    const Index slot = slotOf[it - model.pairList().pairs().begin()];
    if (std::find(sliding.begin(), sliding.end(), slot) != sliding.end()) r.mode = SpringMode::Slide;
  }
  model.restoreSprings(records, f.y);
  return true;
}

// With finite mu (no engagement ramp then) every other contact slot is put in the sliding mode,
// restricted to contacts whose sliding rule is clear of its kink sgn(s) v_t = cone rate (a central
// difference across the kink would mix the two branches); the rest stick.
Frozen makeFrozen(bool lubrication, int n, Real strain, Real imposed, Real engagement = 0,
                  Real mu = std::numeric_limits<Real>::infinity(), bool repulsion = false) {
  for (unsigned seed = 1; seed < 200; ++seed) {
    Scene scene = testing::withAllEffects(testing::bidisperseScene(n, 0.82, seed), mu);
    if (!lubrication) scene.lubrication.reset();
    // lambda = 0.02 a, not the default 0.05: its range of 30 lambda must fit the 16-disc box's pair list.
    if (repulsion)
      scene.optional = testing::userDefaults({"effects.repulsion=on", "repulsion.length=0.02"}).scene.optional;
    scene.friction->engagementOverlap = engagement;
    scene.skin = 0.3;
    std::vector<Vec2> x =
        testing::partiallyRelaxed(scene, testing::randomPositions(scene, seed), 0.04, 200, strain);
    // Unwrap some particles by whole images (the state is unwrapped): nothing may change.
    for (std::size_t i = 0; i < x.size(); i += 3) x[i] += Vec2{strain * scene.ly + scene.lx, scene.ly};
    Frozen f;
    f.model = std::make_unique<StressControlledModel>(scene);
    f.y = f.model->makeState(x, std::vector<Real>(x.size(), 0.1), strain);
    const Evaluation& e = f.model->evaluate(f.y.data());
    bool across = false, clean = true;
    int contacts = 0;
    for (const PairGeometry& g : e.pairs) {
      if (std::abs(g.gap) < 1e-4) clean = false;
      if (engagement > 0 && std::abs(-g.gap - engagement) < 1e-4) clean = false;  // the ramp's kink
      if (lubrication && std::abs(g.reducedGap - 0.5) < 1e-4) clean = false;
      if (g.gap < 0) {
        ++contacts;
        across = across || g.image != 0;
      }
    }
    if (!across || !clean || contacts < n / 2) continue;
    // Spring values: a few 1e-3 (|k_t s| ~ 0.1 of the normal forces), on every owned slot.
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-3e-3, 3e-3);
    const auto& slotOf = f.model->springSlots().slotOf();
    for (std::size_t k = 0; k < slotOf.size(); ++k)
      if (slotOf[k] >= 0) f.y[f.model->layout().spring(slotOf[k])] = u(rng);
    f.model->setImposedStress(imposed);
    if (std::isfinite(mu) && !putEveryOtherContactSliding(f)) continue;
    return f;
  }
  ADD_FAILURE() << "no suitable configuration";
  return {};
}

// Central differences of a vector function of the state, column by column.
Eigen::MatrixXd fdJacobian(std::vector<Real> y,
                           const std::function<Eigen::VectorXd(const std::vector<Real>&)>& f,
                           Index strainIndex) {
  const Eigen::VectorXd f0 = f(y);
  Eigen::MatrixXd J(f0.size(), y.size());
  for (std::size_t c = 0; c < y.size(); ++c) {
    // The strain moves image separations by m L_y dgamma ~ 10 dgamma: a smaller step there.
    const Real h = static_cast<Index>(c) == strainIndex ? kStep / 10 : kStep;
    const Real keep = y[c];
    y[c] = keep + h;
    const Eigen::VectorXd fp = f(y);
    y[c] = keep - h;
    const Eigen::VectorXd fm = f(y);
    y[c] = keep;
    J.col(c) = (fp - fm) / (2 * h);
  }
  return J;
}

// The blocks of a pair force F_i = -F_j that depends on r_ij alone (J = dF_i/dr_ij): dF_i/dx_j =
// J = -dF_i/dx_i, dF_j/dx_i = J = -dF_j/dx_j, and d/dgamma through dr_ij/dgamma = -m L_y x_hat.
void addCentralForceJacobian(Eigen::MatrixXd& K, const StateLayout& L, const PairGeometry& g,
                             const Eigen::Matrix2d& J, Real ly) {
  const Index ci[2] = {L.x(g.i), L.x(g.j)};
  K.block<2, 2>(ci[0], ci[1]) += J;
  K.block<2, 2>(ci[0], ci[0]) -= J;
  K.block<2, 2>(ci[1], ci[1]) -= J;
  K.block<2, 2>(ci[1], ci[0]) += J;
  const Eigen::Vector2d dFi = -g.image * ly * J.col(0);
  K.block<2, 1>(ci[0], L.strain()) += dFi;
  K.block<2, 1>(ci[1], L.strain()) -= dFi;
}

// dF_c/dy assembled by hand from the pair laws: for each contact with J = d(F on i)/d(r_ij) (normal
// plus spring), dF_i/dx_j = J = -dF_i/dx_i, and F_j = -F_i: dF_j/dx_i = J = -dF_j/dx_j; torques do not depend
// on positions; d/ds from forceDerivative; d/dgamma through r_ij's image shift, dr_ij/dgamma = -m L_y x_hat.
Eigen::MatrixXd handContactJacobian(const StressControlledModel& model, const Evaluation& e) {
  const StateLayout& L = model.layout();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * L.particles, L.size());
  // The repulsion, in and out of contact: central, so the same four blocks and no torque.
  if (const RepulsionTerm* term = model.terms().find<RepulsionTerm>())
    for (const PairGeometry& g : e.pairs) {
      if (!term->law().acts(g)) continue;
      addCentralForceJacobian(K, L, g, term->law().forceJacobian(g), model.box().ly());
    }
  const auto& slotOf = model.springSlots().slotOf();
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const PairGeometry& g = e.pairs[k];
    if (g.gap >= 0) continue;
    const Index slot = slotOf[k];
    const Real s = slot >= 0 ? e.state[L.spring(slot)] : 0;
    const Eigen::Matrix2d J = model.terms().find<NormalContactTerm>()->law().forceJacobian(g) + model.terms().springs()->law().forceJacobian(g, s);
    const Index ci[2] = {L.x(g.i), L.x(g.j)};
    // On the engagement ramp (mu = infinity, 0 < d < d_e) the torques a k_t s d / d_e depend on
    // r_ij too: dT_a/dr_ij = -a (k_t s / d_e) n^T for both particles (same sign).
    const Real de = model.terms().springs()->law().parameters().engagementOverlap;
    if (de > 0 && -g.gap < de && slot >= 0) {
      const Eigen::RowVector2d dT =
          -(model.terms().springs()->law().parameters().stiffness * s / de) * Eigen::RowVector2d(g.n.x, g.n.y);
      const Real a[2] = {g.ai, g.aj};
      for (int p = 0; p < 2; ++p) {
        K.block<1, 2>(ci[p] + 2, ci[1]) += a[p] * dT;
        K.block<1, 2>(ci[p] + 2, ci[0]) -= a[p] * dT;
        K(ci[p] + 2, L.strain()) += a[p] * dT(0) * (-g.image * model.box().ly());
      }
    }
    addCentralForceJacobian(K, L, g, J, model.box().ly());
    if (slot >= 0) {
      const PairVector d = model.terms().springs()->law().forceDerivative(g);
      K.block<3, 1>(3 * g.i, L.spring(slot)) += d.head<3>();
      K.block<3, 1>(3 * g.j, L.spring(slot)) += d.tail<3>();
    }
  }
  return K;
}

struct Variant {
  bool lubrication;
  Real engagement;  // TangentialSpringParameters::engagementOverlap (0: no ramp)
  Real mu = std::numeric_limits<Real>::infinity();  // finite: sticking and sliding slots
  bool repulsion = false;  // the short-range repulsion on (a user's defaults for it)
};
std::string describe(const Variant& v) {
  return std::string(v.lubrication ? "lubrication on" : "lubrication off") + ", engagement overlap " +
         std::to_string(v.engagement) + ", mu " + std::to_string(v.mu) + (v.repulsion ? ", repulsion" : "");
}
void PrintTo(const Variant& v, std::ostream* os) { *os << describe(v); }

class ModelJacobians : public ::testing::TestWithParam<Variant> {};

TEST_P(ModelJacobians, ContactForceVectorAgainstFiniteDifferences) {
  const Variant v = GetParam();
  const bool lubrication = v.lubrication;
  Frozen f = makeFrozen(lubrication, 16, 0.37, 1.0, v.engagement, v.mu, v.repulsion);
  ASSERT_TRUE(f.model);
  StressControlledModel& model = *f.model;
  const Eigen::MatrixXd K = handContactJacobian(model, model.evaluate(f.y.data()));
  const Eigen::MatrixXd Kfd = fdJacobian(
      f.y, [&](const std::vector<Real>& y) { return Eigen::VectorXd(model.evaluate(y.data()).directForce); },
      model.layout().strain());
  EXPECT_LT(relativeError(K, Kfd), kFdTolerance) << describe(v);
  // The strain column alone (only the pairs across the sheared boundary contribute to it).
  const Index sc = model.layout().strain();
  ASSERT_GT(K.col(sc).norm(), 0);
  EXPECT_LT((K.col(sc) - Kfd.col(sc)).norm() / K.col(sc).norm(), kFdTolerance) << describe(v);
}

Eigen::MatrixXd dense(const linalg::CscMatrix& m) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(m.rows, m.cols);
  for (long c = 0; c < m.cols; ++c)
    for (long k = m.colPtr[c]; k < m.colPtr[c + 1]; ++k) d(m.rowIdx[k], c) += m.values[k];
  return d;
}

// The Newton matrix of NewtonSystem.hpp, block by block, against what the finite differences and
// the model.md laws say it should hold (the model's own NewtonSystem is private, so a second one is
// linearised at the same evaluation: it is the same class and the same code path).
TEST_P(ModelJacobians, NewtonMatrixBlocks) {
  const Variant v = GetParam();
  const bool lubrication = v.lubrication;
  Frozen f = makeFrozen(lubrication, 16, 0.37, 1.0, v.engagement, v.mu, v.repulsion);
  ASSERT_TRUE(f.model);
  StressControlledModel& model = *f.model;
  const StateLayout& L = model.layout();
  const Index np = 3 * L.particles, n = L.size(), sc = L.strain();
  const Evaluation e = model.evaluate(f.y.data());
  const Real gamma = 0.013, gdot = e.shearRate;
  NewtonSystem ns;
  ns.linearise(model.view(), e, 1);
  ns.factorize(gamma);
  const Eigen::MatrixXd M = dense(ns.matrix());
  ASSERT_EQ(M.rows(), n);
  const Eigen::MatrixXd R = Eigen::MatrixXd(model.resistance().matrix());
  const Eigen::MatrixXd Kfd = fdJacobian(
      f.y, [&](const std::vector<Real>& y) { return Eigen::VectorXd(model.evaluate(y.data()).directForce); },
      sc);
  const std::string what = describe(v);

  // Particle rows, particle and spring columns: R - g gdot R D - g K, (R D)[:, y_i] = R[:, x_i].
  Eigen::MatrixXd expected = -gamma * Kfd.leftCols(sc);
  expected.leftCols(np) += R;
  for (Index i = 0; i < L.particles; ++i) expected.col(L.y(i)).head(np) -= gamma * gdot * R.col(L.x(i));
  EXPECT_LT(relativeError(M.topLeftCorner(np, sc), expected), kFdTolerance) << what;
  // Particle rows, strain column: -(g dF_c/dgamma + c), c = R_FE:E_hat + R u_hat, u_hat = (y_i, 0, -1/2).
  Eigen::VectorXd uhat = Eigen::VectorXd::Zero(np);
  for (Index i = 0; i < L.particles; ++i) {
    uhat(3 * i) = f.y[L.y(i)];
    uhat(3 * i + 2) = -0.5;
  }
  const Eigen::VectorXd strainCol = -(gamma * Kfd.col(sc) + e.strainForcing + R * uhat);
  EXPECT_LT((M.col(sc).head(np) - strainCol).norm() / strainCol.norm(), kFdTolerance) << what;

  // Spring rows. With ds/dt = P(y) f(y) (f the state rates, P the map of the rates onto v_t of
  // model.md §4, transcribed here: v_t = t.(U_j - U_i - m gdot L_y x_hat) - (a_i w_i + a_j w_j)),
  // the spring rows of (I - g J) d = b, rewritten with the exact relation g J_f d = d - b, read
  //   d_s - P d - g G d = b_s - P b,   G = (dP/dy) f = J_s - P J_f  (the turning of t with the pair).
  // NewtonSystem.hpp keeps G, so the expected rows are e_s - P - g (J_s - P J_f) with J_s, J_f from
  // finite differences of rhs. This is exact with lubrication too (G does not involve R). Relaxing
  // slots (out of contact or unowned) carry 1 + g / tau_r on the diagonal and nothing else.
  const Eigen::MatrixXd Jfd = fdJacobian(
      f.y,
      [&](const std::vector<Real>& y) {
        Eigen::VectorXd r(n);
        model.rhs(0, y.data(), r.data());
        return r;
      },
      sc);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(L.springCapacity, n);
  Eigen::MatrixXd springRows = Eigen::MatrixXd::Zero(L.springCapacity, n);
  for (Index s = 0; s < L.springCapacity; ++s) springRows(s, L.spring(s)) = 1 + gamma / 1e-3;
  // A sliding slot on the cone branch (finite mu, sgn(s) v_t > cone rate) follows sgn(s) times the
  // cone rate (mu / k_t) dF_n/dt = c n.(dr/dt), c = -mu k_n / k_t, instead of v_t.
  const auto& slotOf = model.springSlots().slotOf();
  int following = 0, onCone = 0;
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const PairGeometry& g = e.pairs[k];
    const Index slot = slotOf[k];
    if (slot < 0 || g.gap >= 0) continue;
    const Real s = f.y[L.spring(slot)], sign = s >= 0 ? 1 : -1;
    const bool cone = model.springMode(slot) == SpringMode::Slide && sign * e.slidingVelocity[k] > e.coneRate[k];
    if (cone) {
      ++onCone;
      const Real c = -sign * v.mu * model.terms().find<NormalContactTerm>()->law().stiffness() / model.terms().springs()->law().parameters().stiffness;
      P(slot, L.x(g.i)) = -c * g.n.x;
      P(slot, L.y(g.i)) = -c * g.n.y;
      P(slot, L.x(g.j)) = c * g.n.x;
      P(slot, L.y(g.j)) = c * g.n.y;
      P(slot, sc) = -c * g.image * model.box().ly() * g.n.x;
    } else {
      ++following;
      P(slot, L.x(g.i)) = -g.t.x;
      P(slot, L.y(g.i)) = -g.t.y;
      P(slot, L.angle(g.i)) = -g.ai;
      P(slot, L.x(g.j)) = g.t.x;
      P(slot, L.y(g.j)) = g.t.y;
      P(slot, L.angle(g.j)) = -g.aj;
      P(slot, sc) = -g.image * model.box().ly() * g.t.x;
    }
    springRows(slot, L.spring(slot)) = 1;
    const Eigen::RowVectorXd G = Jfd.row(L.spring(slot)) - P.row(slot) * Jfd;
    springRows.row(slot) -= P.row(slot) + gamma * G;
  }
  ASSERT_GT(following, 0);
  if (std::isfinite(v.mu)) {
    ASSERT_GT(onCone, 0) << "no sliding slot on the cone branch";
  }
  // The P entries are exact; G comes from differences (error ~1e-9 of |J| ~ 1e2, times g).
  EXPECT_LT((M.middleRows(np, L.springCapacity) - springRows).norm() / springRows.norm(), kFdTolerance)
      << what;
  EXPECT_GT(P.col(sc).norm(), 0) << "no sticking contact across the sheared boundary";

  // Last row: -g d gdot / dy, 1 - g d gdot / dgamma. Without lubrication gdot = sigma_t - W_xy / A
  // exactly and the finite differences of the model's shear rate are the reference.
  if (!lubrication) {
    const Eigen::MatrixXd dg = fdJacobian(
        f.y,
        [&](const std::vector<Real>& y) {
          return Eigen::VectorXd::Constant(1, model.evaluate(y.data()).shearRate);
        },
        sc);
    Eigen::RowVectorXd lastRow = -gamma * dg.row(0);
    lastRow(sc) += 1;
    EXPECT_LT((M.row(sc) - lastRow).norm() / (gamma * dg.norm()), kFdTolerance) << what;
  } else {
    // With lubrication the Newton matrix keeps R, R_FE and sigma_P frozen (NewtonSystem.hpp). Then
    // gdot = (sigma_t - sigma_I) / sigma_P with sigma_I = (6 pi / A)(W_xy - F_c . V_h) (V_c . R_FE:E =
    // F_c . R^-1 R_FE:E), so d gdot / dy = -(6 pi / A)(dW_xy / dy - V_h^T dF_c / dy) / sigma_P, with
    // dW_xy and dF_c from finite differences and V_h, sigma_P frozen at the base state.
    const Real toStress = 6 * M_PI / model.box().area();
    const Eigen::MatrixXd dW = fdJacobian(
        f.y,
        [&](const std::vector<Real>& y) {
          return Eigen::VectorXd::Constant(1, model.evaluate(y.data()).directStressXY / toStress);
        },
        sc);
    const Eigen::RowVectorXd dgFrozen =
        -toStress * (dW.row(0) - e.velocityUnitRate.transpose() * Kfd) / e.unitRateStressXY;
    Eigen::RowVectorXd lastRow = -gamma * dgFrozen;
    lastRow(sc) += 1;
    EXPECT_LT((M.row(sc) - lastRow).norm() / (gamma * dgFrozen.norm()), kFdTolerance) << what;
  }
}

// The state rates of model.md §5 with the hydrodynamics frozen at a base state: R, R_FE:E_hat and
// sigma_P taken from the base evaluation, everything else (the pair geometry, the contact forces
// and their stresslet, the spring laws and modes) at y. This is the function whose Jacobian the
// Newton matrix holds (NewtonSystem.hpp neglects dR/dy, d(R_FE)/dy and dsigma_P/dy by design);
// without lubrication it is the model's rhs itself (R is the constant drag, R_FE = 0, sigma_P = 1).
class FrozenHydrodynamicsRates {
 public:
  FrozenHydrodynamicsRates(StressControlledModel& model, const std::vector<Real>& base) : model_(model) {
    const Evaluation& e = model.evaluate(base.data());
    resistance_.compute(Eigen::MatrixXd(model.resistance().matrix()));
    strainForcing_ = e.strainForcing;
    velocityUnitRate_ = e.velocityUnitRate;
    unitRateStress_ = e.unitRateStressXY;
  }

  Eigen::VectorXd operator()(const std::vector<Real>& y) const {
    const Evaluation& e = model_.evaluate(y.data());
    const StateLayout& L = model_.layout();
    const Eigen::VectorXd Vc = resistance_.solve(e.directForce);
    const Real toStress = 6 * M_PI / model_.box().area();
    const Real sigmaI = e.directStressXY - toStress * Vc.dot(strainForcing_);
    const Real gdot = (e.imposedStress - sigmaI) / unitRateStress_;
    const Eigen::VectorXd V = Vc + gdot * velocityUnitRate_;
    Eigen::VectorXd rates(L.size());
    for (Index i = 0; i < L.particles; ++i) {
      rates(L.x(i)) = V(3 * i) + gdot * y[L.y(i)];
      rates(L.y(i)) = V(3 * i + 1);
      rates(L.angle(i)) = V(3 * i + 2) - 0.5 * gdot;
    }
    rates(L.strain()) = gdot;
    const TangentialSpring& friction = model_.terms().springs()->law();
    for (Index s = 0; s < L.springCapacity; ++s) rates(L.spring(s)) = -y[L.spring(s)] / friction.parameters().relaxationTime;
    const auto& slotOf = model_.springSlots().slotOf();
    for (std::size_t k = 0; k < e.pairs.size(); ++k) {
      const PairGeometry& g = e.pairs[k];
      const Index slot = slotOf[k];
      if (slot < 0 || g.gap >= 0) continue;
      PairVector pairRates;
      pairRates << rates.segment<3>(3 * g.i), rates.segment<3>(3 * g.j);
      const Real vt = friction.slidingVelocity(g).apply(pairRates, gdot);
      const Real cone = model_.terms().springs()->coneRate(g).apply(pairRates, gdot);
      rates(L.spring(slot)) = TangentialSpring::springRate(model_.springMode(slot), y[L.spring(slot)], vt, cone);
    }
    return rates;
  }

 private:
  StressControlledModel& model_;
  Eigen::LLT<Eigen::MatrixXd> resistance_;
  Eigen::VectorXd strainForcing_, velocityUnitRate_;
  Real unitRateStress_ = 1;
};

// newtonSolve against a dense finite-difference Jacobian J_fd of the rates with the hydrodynamics
// frozen (above): for d random and b = (I - g J_fd) d, newtonSolve(b) must return d to the accuracy
// of the differences. Nothing else is neglected (the geometric part dP/dy of the spring rows is
// kept), so this checks every block, the bordered stress row and column, and the transformation
// of b, sticking and sliding springs included.
//
// Before, the lubricated variants compared against the differences of the full rhs, whose dR/dy
// part the Newton matrix leaves out by design: |x - d| / |d| of 1.5e-3 (g = 1e-3) and 1.4e-2
// (g = 1e-2) on this configuration (6e-3 and 6e-2 on an earlier version) grew like g and were that
// neglected term, not an error in the matrix; they were only printed. Against the frozen rates
// they are 2e-12 and 2e-11.
TEST_P(ModelJacobians, NewtonSolveInvertsFiniteDifferenceNewtonMatrix) {
  const Variant v = GetParam();
  for (Real gamma : {1e-3, 1e-2}) {
    Frozen f = makeFrozen(v.lubrication, 16, 0.37, 1.0, v.engagement, v.mu, v.repulsion);
    ASSERT_TRUE(f.model);
    StressControlledModel& model = *f.model;
    const Index n = model.size();
    const FrozenHydrodynamicsRates frozen(model, f.y);
    // At the base state the frozen rates are the model's.
    Eigen::VectorXd rhs(n);
    model.rhs(0, f.y.data(), rhs.data());
    ASSERT_LT((frozen(f.y) - rhs).norm(), 1e-10 * rhs.norm()) << describe(v);
    const Eigen::MatrixXd Jfd = fdJacobian(f.y, frozen, model.layout().strain());
    std::mt19937 rng(3);
    std::uniform_real_distribution<Real> u(-1, 1);
    Eigen::VectorXd d(n);
    for (Index k = 0; k < n; ++k) d(k) = u(rng);
    Eigen::VectorXd b = d - gamma * Jfd * d;
    model.newtonSetup(0, f.y.data(), gamma, false);
    model.newtonSolve(b.data());
    const Real err = (b - d).norm() / d.norm();
    // The same with J flipped in sign: what a sign error costs.
    Eigen::VectorXd bWrong = d + gamma * Jfd * d;
    model.newtonSolve(bWrong.data());
    const Real wrong = (bWrong - d).norm() / d.norm();
    std::cout << "[ newton  ] " << describe(v) << ", gamma " << gamma << ": |x - d| / |d| = " << err
              << "  (with J -> -J: " << wrong << ", gamma |J_fd| = " << gamma * Jfd.norm() << ")\n";
    // Measured ~1e-10 (finite-difference error amplified by the solve); a sign error in any block
    // gives O(1) (the J -> -J line), dropping the dP/dy term gave ~1e-4..1e-3.
    EXPECT_LT(err, 1e-6) << describe(v) << ", gamma " << gamma;
    EXPECT_GT(wrong, 1e-2) << describe(v) << ", gamma " << gamma;
  }
}

// The engagement ramp (TangentialSpringParameters::engagementOverlap, d_e = 0.05 so that most
// contacts of the frozen configuration, with overlaps up to 0.04, are on it) in its own cases; the
// finite friction (mu = 0.5, where the ramp does not apply) with sticking and sliding slots.
INSTANTIATE_TEST_SUITE_P(Variants, ModelJacobians,
                         ::testing::Values(Variant{false, 0}, Variant{true, 0}, Variant{false, 0.05},
                                           Variant{true, 0.05}, Variant{false, 0, 0.5}, Variant{true, 0, 0.5},
                                           Variant{false, 0.05, std::numeric_limits<Real>::infinity(), true},
                                           Variant{true, 0, 0.5, true}),
                         [](const ::testing::TestParamInfo<Variant>& info) {
                           return std::string(info.param.lubrication ? "Lubrication" : "NoLubrication") +
                                  (info.param.engagement > 0 ? "EngagementRamp" : "NoRamp") +
                                  (std::isfinite(info.param.mu) ? "FiniteFriction" : "") +
                                  (info.param.repulsion ? "Repulsion" : "");
                         });

}  // namespace
}  // namespace shearjam
