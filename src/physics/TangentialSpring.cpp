#include "shearjam/physics/TangentialSpring.hpp"

#include <algorithm>

#include "shearjam/core/Errors.hpp"

namespace shearjam {

TangentialSpring::TangentialSpring(TangentialSpringParameters p, Real boxHeight) : p_(p), boxHeight_(boxHeight) {
  if (!(p_.stiffness > 0)) throw InputError("friction: tangential stiffness must be positive");
  if (!(p_.friction > 0)) throw InputError("friction: mu must be positive (mu = 0 means no springs)");
  if (!(p_.relaxationTime > 0)) throw InputError("friction: relaxation time must be positive");
  if (!(p_.engagementOverlap >= 0)) throw InputError("friction: engagement overlap must be >= 0");
}

Real TangentialSpring::engagement(const PairGeometry& g) const {
  if (p_.engagementOverlap <= 0 || finiteFriction()) return 1;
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
  if (e > 0 && e < 1) J -= (p_.stiffness * s / p_.engagementOverlap) * t * n.transpose();
  return J;
}

PairVector TangentialSpring::forceDerivative(const PairGeometry& g) const { return force(g, 1.0); }

RateRow TangentialSpring::slidingVelocity(const PairGeometry& g) const {
  RateRow row;
  row.onParticles << -g.t.x, -g.t.y, -g.ai, g.t.x, g.t.y, -g.aj;
  // The image of j moves with U_j - m gdot L_y x_hat.
  row.onStrain = -g.image * boxHeight_ * g.t.x;
  return row;
}

RateRow TangentialSpring::coneRate(const PairGeometry& g, Real normalStiffness) const {
  // F_n = k_n (a_i + a_j - r): dF_n/dt = -k_n n . dr/dt, dr/dt = U_j - U_i - m gdot L_y x_hat.
  const Real c = -p_.friction * normalStiffness / p_.stiffness;
  RateRow row;
  row.onParticles << -c * g.n.x, -c * g.n.y, 0, c * g.n.x, c * g.n.y, 0;
  row.onStrain = -c * g.image * boxHeight_ * g.n.x;
  return row;
}

bool TangentialSpring::coneBranchActive(SpringMode mode, Real s, Real vt, Real coneRate) {
  if (mode == SpringMode::Stick) return false;
  const Real sign = s >= 0 ? 1 : -1;
  return sign * vt > coneRate;
}

Real TangentialSpring::springRate(SpringMode mode, Real s, Real vt, Real coneRate) {
  if (!coneBranchActive(mode, s, vt, coneRate)) return vt;
  return s >= 0 ? coneRate : -coneRate;
}

std::vector<ParameterDecl> tangentialSpringParameters() {
  return {realParameter("friction", "tangential_stiffness", "F0/a", "0", 0, 1e9, "k_t; 0 means 0.5 k_n"),
          realParameter("friction", "relaxation_time", "t0", "1e-3", 0, 1,
                        "out of contact a spring relaxes as ds/dt = -s/tau", true),
          realParameter("friction", "engagement_overlap", "a", "2e-4", 0, 0.1,
                        "mu = inf only: the spring force engages linearly over this overlap (0: a jump at contact "
                        "break)")};
}

}  // namespace shearjam
