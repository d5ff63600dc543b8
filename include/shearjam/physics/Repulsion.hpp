#pragma once
// Short-range repulsion between the surfaces, an electrostatic-like (screened double-layer) force
// (of the kind Mari et al., J. Rheol. 58, 1693 (2014) use), model.md §4: normal and repulsive, of
// magnitude F = F_R exp(-h / lambda) for a surface gap h >= 0 and F_R once the surfaces touch (an
// overlap is the contact's to resist; growing the exponential into it would stiffen contacts).
// On i it acts as -F n, on j as +F n; no torque, no state. Optional: `[effects] repulsion`, listed
// in physics/OptionalEffects.cpp (repulsionEffect(), below, is all the rest of the code sees of it).
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "shearjam/core/Errors.hpp"
#include "shearjam/core/ParameterDecl.hpp"
#include "shearjam/core/SymTensor2.hpp"
#include "shearjam/physics/OptionalEffect.hpp"
#include "shearjam/physics/PairGeometry.hpp"
#include "shearjam/physics/PairTerm.hpp"

namespace shearjam {

// The case-file keys of this effect (see docs/case-file.md); the defaults below come from them.
inline std::vector<ParameterDecl> repulsionParameters() {
  return {realParameter("repulsion", "force", "F0", "1", 0, 1e9, "F_R: the repulsion at contact", true),
          realParameter("repulsion", "length", "a", "0.05", 0, 1,
                        "lambda: the repulsion decays as exp(-h / lambda) with the surface gap h", true)};
}

struct RepulsionParameters {
  Real force = declaredDefault(repulsionParameters(), "repulsion", "force");    // F_R in F0
  Real length = declaredDefault(repulsionParameters(), "repulsion", "length");  // lambda in a
};

class Repulsion {
 public:
  // Beyond a gap of this many decay lengths the force (below 1e-13 F_R) is dropped, so that the
  // pair list stays short; the cut is below any tolerance the integrator is given.
  static constexpr Real kRangeInLengths = 30;

  explicit Repulsion(RepulsionParameters p) : p_(p), range_(kRangeInLengths * p.length) {
    if (!(p_.force > 0)) throw InputError("repulsion: force must be positive");
    if (!(p_.length > 0)) throw InputError("repulsion: length must be positive");
  }

  const RepulsionParameters& parameters() const { return p_; }
  // The surface gap, in a, below which a pair repels.
  Real range() const { return range_; }
  bool acts(const PairGeometry& g) const { return g.gap < range(); }

  // F >= 0, the magnitude along -n on i.
  Real magnitude(const PairGeometry& g) const {
    return acts(g) ? p_.force * std::exp(-std::max(g.gap, Real(0)) / p_.length) : 0;
  }
  // Force on i (the force on j is its opposite).
  Vec2 forceOnI(const PairGeometry& g) const { return -magnitude(g) * g.n; }
  // d(force on i)/d(r_ij), 2x2. With F_i = -F(h) n, dh/dr = n^T and dn/dr = t t^T / r:
  // -F'(h) n n^T - (F / r) t t^T, where F' = -F / lambda apart and 0 in contact.
  Eigen::Matrix2d forceJacobian(const PairGeometry& g) const {
    const Real F = magnitude(g), dFdh = g.gap > 0 ? -F / p_.length : 0;
    const Eigen::Vector2d n(g.n.x, g.n.y), t(g.t.x, g.t.y);
    return -dFdh * n * n.transpose() - (F / g.distance) * t * t.transpose();
  }
  // The pair's stresslet W = sym(r_ij, F_i) (model.md §5), whole; the bulk stress carries 6 pi / A.
  SymTensor2 stresslet(const PairGeometry& g) const { return sym(g.r, forceOnI(g)); }

 private:
  RepulsionParameters p_;
  Real range_;  // derived once
};

// The repulsion as a direct term (`[effects] repulsion`): acts over its own range, in and out of
// contact; its stresslet is reported apart from the contacts' (StressBreakdown::nonContact).
class RepulsionTerm final : public DirectPairTerm {
 public:
  explicit RepulsionTerm(RepulsionParameters p) : law_(p) {}
  const Repulsion& law() const { return law_; }

  std::string_view name() const override { return "repulsion"; }
  Real reducedRange(Real smallestRadius) const override { return law_.range() / smallestRadius; }
  StressSource stressSource() const override { return StressSource::NonContact; }
  bool acts(const PairGeometry& g) const override { return law_.acts(g); }
  PairVector force(const PairState& p) const override { return centralPairForce(law_.forceOnI(p.geometry)); }
  void addJacobian(const PairState& p, PairForceJacobian& J) const override {
    J.force += law_.forceJacobian(p.geometry);
  }

 private:
  Repulsion law_;
};

// The effect as the case file switches it on: `[effects] repulsion = on` and its section.
inline OptionalEffect repulsionEffect() {
  return {.name = "repulsion",
          .what = "the short-range repulsion between the surfaces",
          .sectionHelp = "Short-range repulsion F_R exp(-h / lambda) (model.md §4).",
          .parameters = repulsionParameters(),
          .makeTerm = [](const EffectValues& v) -> std::unique_ptr<const DirectPairTerm> {
            return std::make_unique<const RepulsionTerm>(RepulsionParameters{v("force"), v("length")});
          }};
}

}  // namespace shearjam
