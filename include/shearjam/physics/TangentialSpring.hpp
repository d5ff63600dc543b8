#pragma once
// Tangential spring with a Coulomb cap, model.md §4 (Luding, Granular Matter 10, 235 (2008); in 2D
// the spring is one scalar s along t). Force on i: +k_t s t, on j: -k_t s t; torques a_i k_t s and
// a_j k_t s. The spring history s is ODE state; this class only evaluates laws of it.
#include "shearjam/core/ParameterDecl.hpp"
#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "shearjam/physics/NormalContact.hpp"
#include "shearjam/physics/PairGeometry.hpp"
#include "shearjam/physics/PairTerm.hpp"
#include "shearjam/physics/PairVectors.hpp"

namespace shearjam {

// The case-file keys this component owns (see docs/case-file.md); the defaults below come from them.
std::vector<ParameterDecl> tangentialSpringParameters();

struct TangentialSpringParameters {
  // k_t in F0/a. No default here: the case's default is 0.5 k_n (run/RunSetup), which this struct
  // cannot know; NaN makes a forgotten value fail in the constructor.
  Real stiffness = std::numeric_limits<Real>::quiet_NaN();
  // mu; infinity: never slides. No default here: [effects] friction declares it (run/RunSetup).
  Real friction = std::numeric_limits<Real>::quiet_NaN();
  // tau_r: out of contact ds/dt = -s / tau_r
  Real relaxationTime = declaredDefault(tangentialSpringParameters(), "friction", "relaxation_time");
  // The spring force engages linearly over this overlap: F_t = k_t s min(1, d / d_e). Our choice,
  // not in the references: with mu = infinity the spring force would otherwise jump to zero when a
  // loaded contact opens, a discontinuity of the right-hand side at every contact break (measured:
  // ten times more Newton failures). With finite mu the Coulomb cap already makes it continuous,
  // and the ramp is not applied. 0 switches the ramp off.
  Real engagementOverlap = declaredDefault(tangentialSpringParameters(), "friction", "engagement_overlap");
};

// Whether a contact spring follows the surfaces (stick) or rides the Coulomb cone (slide).
enum class SpringMode { Stick, Slide };

// Coefficients of a linear map of the state rates onto a pair scalar: the rates of x_i, y_i,
// theta_i, x_j, y_j, theta_j, and of the strain (through the Lees–Edwards image velocity).
struct RateRow {
  PairVector onParticles = PairVector::Zero();
  Real onStrain = 0;
  Real apply(const PairVector& pairRates, Real strainRate) const {
    return onParticles.dot(pairRates) + onStrain * strainRate;
  }
};

class TangentialSpring {
 public:
  explicit TangentialSpring(TangentialSpringParameters p);

  const TangentialSpringParameters& parameters() const { return p_; }
  bool finiteFriction() const { return p_.friction < std::numeric_limits<Real>::infinity(); }

  // min(1, d / d_e) for the overlap d of a contact; with a locked phase (PairGeometry::lockedPhase)
  // 0 Open, d / d_e Engaging (continued linearly past both ends), 1 Engaged.
  Real engagement(const PairGeometry& g) const;
  // The overlap over which the force engages: d_e with mu = infinity, 0 (no ramp) otherwise; the
  // spring's kinks are at h = 0 and d = -h = d_e (dynamics/ContactPhases).
  Real rampWidth() const { return finiteFriction() ? 0 : p_.engagementOverlap; }
  // (F_i, T_i, F_j, T_j) for spring value s.
  PairVector force(const PairGeometry& g, Real s) const;
  // d(force on i)/d(r_ij) at fixed s: -(k_t s e / r) n t^T (from dt/dr = -n t^T / r), plus the
  // engagement ramp's k_t s t (de/dd)(dd/dr) with dd/dr = -n^T.
  Eigen::Matrix2d forceJacobian(const PairGeometry& g, Real s) const;
  // d(F_i, T_i, F_j, T_j)/ds.
  PairVector forceDerivative(const PairGeometry& g) const;

  // Relative surface velocity of j against i at the contact,
  // v_t = t.(dr_ij/dt) - (a_i omega_i + a_j omega_j), as a map of the state rates (dr_ij/dt with
  // the image term, LeesEdwardsBox::separationRate).
  RateRow slidingVelocity(const PairGeometry& g) const;

  // --- the Coulomb rule (model.md §4; numerics.md "Friction and switches"), all of it: the rate law
  // and the switches that ModelEvents applies at the roots.
  // The rate with a continuous right-hand side: sticking, ds/dt = v_t; sliding,
  // ds/dt = sgn(s) min(sgn(s) v_t, cone rate).
  static Real springRate(SpringMode mode, Real s, Real vt, Real coneRate);
  static bool coneBranchActive(SpringMode mode, Real s, Real vt, Real coneRate) {
    return mode == SpringMode::Slide && outwardExcess(s, vt, coneRate) > 0;
  }
  // sgn(s) v_t - cone rate: positive while the surfaces pull a sliding spring outwards faster than
  // the cone moves (it rides the cone), negative when it would turn inwards: the sliding rule's
  // kink, a sliding slot's stick function.
  static Real outwardExcess(Real s, Real vt, Real coneRate) { return (s >= 0 ? 1 : -1) * vt - coneRate; }
  // At contact onset the cone has zero radius: the contact slides from the start when the surfaces
  // move tangentially faster than the cone opens.
  static bool slidesAtOnset(Real vt, Real coneRate) { return std::abs(vt) > coneRate; }
  // The spring of a contact that forms sliding: on the zero cone, with the sign of v_t (the sliding
  // rule reads its direction from sgn(s)).
  static Real onsetSlidingSpring(Real vt) { return (vt >= 0 ? 1 : -1) * std::numeric_limits<Real>::min(); }
  // A sliding spring that sticks again steps just inside the cone, so that it does not slip again at
  // once (without this margin contacts chattered between the modes without progress).
  static Real stuckAgain(Real s) { return s * (1 - kStickMargin); }
  static constexpr Real kStickMargin = 1e-3;  // relative step inside the cone

 private:
  TangentialSpringParameters p_;
};

// The tangential spring as a direct term (`[effects] friction`, needs the contact) and the law of its
// state, the one pair state of the model: the spring rate, its linearisation for the Newton matrix
// and the Coulomb cone that the stick/slip switches test (model.md §4). The cone mu F_n is the
// normal contact's, so the term holds that law too.
class TangentialSpringTerm final : public DirectPairTerm {
 public:
  TangentialSpringTerm(TangentialSpringParameters p, NormalContactParameters contact);
  const TangentialSpring& law() const { return law_; }
  const NormalContact& contact() const { return contact_; }
  bool finiteFriction() const { return law_.finiteFriction(); }

  // --- the direct force
  std::string_view name() const override { return "friction"; }
  Real reducedRange(Real) const override { return 0; }
  StressSource stressSource() const override { return StressSource::Contact; }
  bool acts(const PairGeometry& g) const override { return NormalContact::inContact(g); }
  PairVector force(const PairState& p) const override { return law_.force(p.geometry, p.spring); }
  // Only a pair with a slot has a spring to differentiate by (a touching pair without one carries
  // s = 0 and no force).
  void addJacobian(const PairState& p, PairForceJacobian& J) const override;

  // --- the state rate
  // 1 / tau_r: out of contact ds/dt = -s / tau_r.
  Real relaxationRate() const { return relaxationRate_; }
  // (mu / k_t) dF_n/dt: the rate at which the cone radius mu F_n / k_t moves, as a map of the state
  // rates (finite mu).
  RateRow coneRate(const PairGeometry& g) const;
  struct ContactRate {
    Real rate = 0;             // ds/dt
    Real slidingVelocity = 0;  // v_t
    Real coneRate = 0;         // the cone radius' rate (finite mu only; 0 otherwise)
  };
  // A touching pair's spring rate at state rates `pairRates` (x, y, theta of i then j) and gdot.
  ContactRate contactRate(const PairGeometry& g, SpringMode mode, Real s, const PairVector& pairRates,
                          Real shearRate) const;
  // d(ds/dt) of a touching pair: the row of the rate law in the state rates (P, NewtonSystem.hpp)
  // and its geometric part d(ds/dt)/d(r_ij) at fixed rates, for the pair's relative velocity w = dr_ij/dt.
  struct LinearisedRate {
    RateRow row;
    Eigen::RowVector2d geometric = Eigen::RowVector2d::Zero();
  };
  LinearisedRate linearisedRate(const PairGeometry& g, SpringMode mode, Real s, const ContactRate& rate,
                                Vec2 relativeVelocity) const;

  // --- the switches (model.md §4; numerics.md "Friction and switches")
  // mu k_n d - k_t |s|: positive inside the Coulomb cone, zero on it.
  Real slipMargin(const PairGeometry& g, Real s) const {
    return frictionTimesNormalStiffness_ * (-g.gap) - law_.parameters().stiffness * std::abs(s);
  }
  // The spring exactly on the cone, |k_t s| = mu F_n, with the sign of `direction`.
  Real onCone(const PairGeometry& g, Real direction) const {
    return (direction >= 0 ? 1 : -1) * law_.parameters().friction * contact_.normalForce(g) / law_.parameters().stiffness;
  }

 private:
  TangentialSpring law_;
  NormalContact contact_;
  // Derived once from the parameters: 1 / tau_r, mu k_n, and the cone rate's factor
  // c = -mu k_n / k_t (dF_n/dt = -k_n n . dr/dt).
  Real relaxationRate_, frictionTimesNormalStiffness_, coneFactor_;
};

}  // namespace shearjam
