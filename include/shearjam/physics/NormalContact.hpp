#pragma once
// Soft-constraint normal contact, model.md §4: F_n = k_n d for an overlap d = -h > 0; on i it acts
// as -F_n n, on j as +F_n n (Mari et al., J. Rheol. 58, 1693 (2014), Sec. II).
#include "shearjam/core/ParameterDecl.hpp"
#include <Eigen/Core>

#include "shearjam/physics/PairGeometry.hpp"
#include "shearjam/physics/PairTerm.hpp"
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
  // Touching: the surfaces overlap, or the locked phase says so (PairGeometry::lockedPhase).
  static bool inContact(const PairGeometry& g) {
    return g.lockedPhase ? *g.lockedPhase != ContactPhase::Open : g.gap < 0;
  }
  Real normalForce(const PairGeometry& g) const { return inContact(g) ? -p_.stiffness * g.gap : 0; }
  // Force on i (the force on j is its opposite; no torque).
  Vec2 forceOnI(const PairGeometry& g) const { return -normalForce(g) * g.n; }
  // d(force on i)/d(r_ij), 2x2: k_n (n n^T - (d/r) t t^T) inside contact, zero outside.
  Eigen::Matrix2d forceJacobian(const PairGeometry& g) const;

 private:
  NormalContactParameters p_;
};

// The normal contact as a direct term (`[effects] contact`): acts while the surfaces overlap, a
// central force, part of the contact stress.
class NormalContactTerm final : public DirectPairTerm {
 public:
  explicit NormalContactTerm(NormalContactParameters p) : law_(p) {}
  const NormalContact& law() const { return law_; }

  std::string_view name() const override { return "contact"; }
  Real reducedRange(Real) const override { return 0; }
  StressSource stressSource() const override { return StressSource::Contact; }
  bool acts(const PairGeometry& g) const override { return NormalContact::inContact(g); }
  PairVector force(const PairState& p) const override { return centralPairForce(law_.forceOnI(p.geometry)); }
  void addJacobian(const PairState& p, PairForceJacobian& J) const override {
    J.force += law_.forceJacobian(p.geometry);
  }

 private:
  NormalContact law_;
};

}  // namespace shearjam
