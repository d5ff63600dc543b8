#include "shearjam/physics/TangentialSpring.hpp"

#include <algorithm>

#include "shearjam/core/Errors.hpp"

namespace shearjam {

TangentialSpring::TangentialSpring(TangentialSpringParameters p) : p_(p) {
  if (!(p_.stiffness > 0)) throw InputError("friction: tangential stiffness must be positive");
  if (!(p_.friction > 0)) throw InputError("friction: mu must be positive (mu = 0 means no springs)");
  if (!(p_.relaxationTime > 0)) throw InputError("friction: relaxation time must be positive");
  if (!(p_.engagementOverlap >= 0)) throw InputError("friction: engagement overlap must be >= 0");
}

Real TangentialSpring::engagement(const PairGeometry& g) const {
  if (rampWidth() <= 0) return 1;
  if (g.lockedPhase) {
    switch (*g.lockedPhase) {
      case ContactPhase::Open: return 0;
      case ContactPhase::Engaging: return -g.gap / p_.engagementOverlap;
      case ContactPhase::Engaged: return 1;
    }
  }
  return std::clamp(-g.gap / p_.engagementOverlap, Real(0), Real(1));
}

PairVector TangentialSpring::force(const PairGeometry& g, Real s) const {
  const Real f = p_.stiffness * s * engagement(g);
  PairVector out;
  out << f * g.t.x, f * g.t.y, g.ai * f, -f * g.t.x, -f * g.t.y, g.aj * f;
  return out;
}

Eigen::Matrix2d TangentialSpring::forceJacobian(const PairGeometry& g, Real s) const {
  const Eigen::Vector2d n(g.n.x, g.n.y), t(g.t.x, g.t.y);
  const Real e = engagement(g);
  Eigen::Matrix2d J = -(p_.stiffness * s * e / g.distance) * n * t.transpose();
  const bool onRamp = g.lockedPhase ? *g.lockedPhase == ContactPhase::Engaging && rampWidth() > 0 : e > 0 && e < 1;
  if (onRamp) J -= (p_.stiffness * s / p_.engagementOverlap) * t * n.transpose();
  return J;
}

PairVector TangentialSpring::forceDerivative(const PairGeometry& g) const { return force(g, 1.0); }

RateRow TangentialSpring::slidingVelocity(const PairGeometry& g) const {
  RateRow row;
  row.onParticles << -g.t.x, -g.t.y, -g.ai, g.t.x, g.t.y, -g.aj;
  // The strain moves the image of j: t . dr_ij/dgamma.
  row.onStrain = dot(g.t, g.byStrain);
  return row;
}

Real TangentialSpring::springRate(SpringMode mode, Real s, Real vt, Real coneRate) {
  if (!coneBranchActive(mode, s, vt, coneRate)) return vt;
  return s >= 0 ? coneRate : -coneRate;
}

TangentialSpringTerm::TangentialSpringTerm(TangentialSpringParameters p, NormalContactParameters contact)
    : law_(p),
      contact_(contact),
      relaxationRate_(1 / p.relaxationTime),
      frictionTimesNormalStiffness_(p.friction * contact.stiffness),
      coneFactor_(-p.friction * contact.stiffness / p.stiffness) {}

RateRow TangentialSpringTerm::coneRate(const PairGeometry& g) const {
  // F_n = k_n (a_i + a_j - r): dF_n/dt = -k_n n . dr/dt, dr/dt = U_j - U_i - m gdot L_y x_hat.
  const Real c = coneFactor_;
  RateRow row;
  row.onParticles << -c * g.n.x, -c * g.n.y, 0, c * g.n.x, c * g.n.y, 0;
  // c n . dr_ij/dgamma (along x only).
  row.onStrain = c * g.byStrain.x * g.n.x;
  return row;
}

void TangentialSpringTerm::addJacobian(const PairState& p, PairForceJacobian& J) const {
  if (p.slot < 0) return;
  const PairGeometry& g = p.geometry;
  const Eigen::Matrix2d Js = law_.forceJacobian(g, p.spring);
  J.force += Js;
  // T_a = a_a k_t s e(d): dT_a/dr = a_a t^T J_spring (t^T J_spring picks the ramp term).
  J.torque += Eigen::RowVector2d(g.t.x, g.t.y) * Js;
  J.bySpring += law_.forceDerivative(g);
}

TangentialSpringTerm::ContactRate TangentialSpringTerm::contactRate(const PairGeometry& g, SpringMode mode, Real s,
                                                                    const PairVector& pairRates, Real shearRate) const {
  ContactRate r;
  r.slidingVelocity = law_.slidingVelocity(g).apply(pairRates, shearRate);
  r.rate = r.slidingVelocity;
  if (finiteFriction()) {
    r.coneRate = coneRate(g).apply(pairRates, shearRate);
    r.rate = TangentialSpring::springRate(mode, s, r.slidingVelocity, r.coneRate);
  }
  return r;
}

// In contact the spring follows v_t or, sliding on the cone branch (finite mu), sgn(s) times the
// cone rate. v_t = t.w - ... and the cone rate c n.w, with dt/dr = -n t^T / r and dn/dr = t t^T / r.
TangentialSpringTerm::LinearisedRate TangentialSpringTerm::linearisedRate(const PairGeometry& g, SpringMode mode, Real s,
                                                                          const ContactRate& rate, Vec2 w) const {
  const bool cone = finiteFriction() && TangentialSpring::coneBranchActive(mode, s, rate.slidingVelocity, rate.coneRate);
  LinearisedRate out;
  out.row = cone ? coneRate(g) : law_.slidingVelocity(g);
  const Eigen::RowVector2d tT(g.t.x, g.t.y);
  if (cone) {
    out.geometric = coneFactor_ * (g.t.x * w.x + g.t.y * w.y) / g.distance * tT;
  } else {
    out.geometric = -(g.n.x * w.x + g.n.y * w.y) / g.distance * tT;
  }
  // The cone branch's rate is sgn(s) times the cone rate.
  if (cone && s < 0) {
    out.row.onParticles = -out.row.onParticles;
    out.row.onStrain = -out.row.onStrain;
    out.geometric = -out.geometric;
  }
  return out;
}

std::vector<ParameterDecl> tangentialSpringParameters() {
  return {realParameter("friction", "tangential_stiffness", "F0/a", "0", 0, 1e9, "k_t; 0 means 0.5 k_n"),
          realParameter("friction", "relaxation_time", "t0", "1e-3", 0, 1,
                        "out of contact a spring relaxes as ds/dt = -s/tau", true),
          realParameter("friction", "engagement_overlap", "a", "6e-5", 0, 0.1,
                        "mu = inf only: the spring force engages linearly over this overlap (0: a jump at contact "
                        "break); the default engages it over the normal force k_n x 6e-5 = 0.03 F0 at k_n = 500")};
}

}  // namespace shearjam
