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
  return {realParameter("contact", "normal_stiffness", "F0/a", "500", 0, 1e9,
                        "k_n; 500 keeps the largest overlap below 2% of a (the paper's rule) at N = 250, phi 0.77-0.84, "
                        "and N = 1000, phi 0.80; 150 broke it at N = 500, phi 0.76-0.80 "
                        "(docs/validation/kn_study/README.md)",
                        true)};
}

}  // namespace shearjam
