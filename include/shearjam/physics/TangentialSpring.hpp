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
  // k_t in F0/a. No default here: the case's default is 0.5 k_n (app/RunSetup), which this struct
  // cannot know; NaN makes a forgotten value fail in the constructor.
  Real stiffness = std::numeric_limits<Real>::quiet_NaN();
  // mu; infinity: never slides. No default here: [effects] friction declares it (app/CaseSchema).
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
  TangentialSpring(TangentialSpringParameters p, Real boxHeight);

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
  // v_t = t.(U_j - U_i) - (a_i omega_i + a_j omega_j), as a map of the state rates.
  RateRow slidingVelocity(const PairGeometry& g) const;
  // (mu / k_t) dF_n/dt for normal stiffness k_n: the rate at which the cone radius mu F_n / k_t moves.
  RateRow coneRate(const PairGeometry& g, Real normalStiffness) const;

  // The Coulomb rule with a continuous rate (numerics.md "Friction and switches"): sticking,
  // ds/dt = v_t; sliding, ds/dt = sgn(s) min(sgn(s) v_t, cone rate).
  static Real springRate(SpringMode mode, Real s, Real vt, Real coneRate);
  static bool coneBranchActive(SpringMode mode, Real s, Real vt, Real coneRate);

 private:
  TangentialSpringParameters p_;
  Real boxHeight_;
};

// The tangential spring as a direct term (`[effects] friction`, needs the contact) and the law of its
// state, the one pair state of the model: the spring rate, its linearisation for the Newton matrix
// and the Coulomb cone that the stick/slip switches test (model.md §4). The cone mu F_n is the
// normal contact's, so the term holds that law too.
class TangentialSpringTerm final : public DirectPairTerm {
 public:
  TangentialSpringTerm(TangentialSpringParameters p, Real boxHeight, NormalContactParameters contact)
      : law_(p, boxHeight), contact_(contact) {}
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
  Real relaxationRate() const { return 1 / law_.parameters().relaxationTime; }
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
    return law_.parameters().friction * contact_.stiffness() * (-g.gap) - law_.parameters().stiffness * std::abs(s);
  }
  // The spring exactly on the cone, |k_t s| = mu F_n, with the sign of `direction`.
  Real onCone(const PairGeometry& g, Real direction) const {
    return (direction >= 0 ? 1 : -1) * law_.parameters().friction * contact_.normalForce(g) / law_.parameters().stiffness;
  }

 private:
  TangentialSpring law_;
  NormalContact contact_;
};

}  // namespace shearjam
