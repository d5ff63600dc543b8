#include "shearjam/physics/NormalContact.hpp"

#include "shearjam/core/Errors.hpp"

namespace shearjam {

NormalContact::NormalContact(NormalContactParameters p) : p_(p) {
  if (!(p_.stiffness > 0)) throw InputError("contact: stiffness must be positive");
}

Eigen::Matrix2d NormalContact::forceJacobian(const PairGeometry& g) const {
  Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
  if (!inContact(g)) return J;
  // F_i = -k_n (a_i + a_j - r) n, with dn/dr = t t^T / r.
  const Real d = -g.gap;
  const Eigen::Vector2d n(g.n.x, g.n.y), t(g.t.x, g.t.y);
  J = p_.stiffness * (n * n.transpose() - (d / g.distance) * t * t.transpose());
  return J;
}

std::vector<ParameterDecl> normalContactParameters() {
  return {realParameter("contact", "normal_stiffness", "F0/a", "2000", 0, 1e9,
                        "k_n; the paper takes it large enough that overlaps stay below 2% of a below isotropic jamming: check max_overlap in summary.json",
                        true)};
}

}  // namespace shearjam
