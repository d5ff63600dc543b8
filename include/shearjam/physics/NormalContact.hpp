#pragma once
// Soft-constraint normal contact, model.md §4: F_n = k_n d for an overlap d = -h > 0; on i it acts
// as -F_n n, on j as +F_n n (Mari et al., J. Rheol. 58, 1693 (2014), Sec. II).
#include "shearjam/core/ParameterDecl.hpp"
#include <Eigen/Core>

#include "shearjam/physics/PairGeometry.hpp"
#include "shearjam/physics/PairVectors.hpp"

namespace shearjam {

// The case-file keys this component owns (see docs/case-file.md); the defaults below come from them.
std::vector<ParameterDecl> normalContactParameters();

struct NormalContactParameters {
  Real stiffness = declaredDefault(normalContactParameters(), "contact", "normal_stiffness");  // k_n in F0/a
};

class NormalContact {
 public:
  explicit NormalContact(NormalContactParameters p);

  Real stiffness() const { return p_.stiffness; }
  static bool inContact(const PairGeometry& g) { return g.gap < 0; }
  Real normalForce(const PairGeometry& g) const { return inContact(g) ? -p_.stiffness * g.gap : 0; }
  // Force on i (the force on j is its opposite; no torque).
  Vec2 forceOnI(const PairGeometry& g) const { return -normalForce(g) * g.n; }
  // d(force on i)/d(r_ij), 2x2: k_n (n n^T - (d/r) t t^T) inside contact, zero outside.
  Eigen::Matrix2d forceJacobian(const PairGeometry& g) const;

 private:
  NormalContactParameters p_;
};

}  // namespace shearjam
