#include "shearjam/dynamics/StressBreakdown.hpp"

#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/dynamics/StressScale.hpp"

namespace shearjam {
namespace {

PairVector pairSlice(const Eigen::VectorXd& v, const PairGeometry& g) {
  PairVector out;
  out << v.segment<3>(3 * g.i), v.segment<3>(3 * g.j);
  return out;
}

}  // namespace

StressBreakdown computeStress(const StressControlledModel& model, const Evaluation& e) {
  StressBreakdown out;
  const std::size_t N = e.position.size();
  out.perParticle.assign(N, SymTensor2{});
  const Real area = model.box().area();
  const Real gdot = e.shearRate;
  SymTensor2 contactSum, stressletContact, stressletUnit;
  if (const auto& contact = model.contact()) {
    const auto& friction = model.friction();
    for (std::size_t k = 0; k < e.pairs.size(); ++k) {
      const PairGeometry& g = e.pairs[k];
      if (!NormalContact::inContact(g)) continue;
      Vec2 F = contact->forceOnI(g);
      if (friction) {
        const PairVector fs = friction->force(g, model.springValue(e.state.data(), k));
        F += Vec2{fs(0), fs(1)};
      }
      const SymTensor2 W = sym(g.r, F);
      contactSum += W;
      out.perParticle[g.i] += (g.ai / (g.ai + g.aj)) * W;
      out.perParticle[g.j] += (g.aj / (g.ai + g.aj)) * W;
    }
  }
  SymTensor2 repulsionSum;
  if (const auto& repulsion = model.repulsion()) {
    for (const PairGeometry& g : e.pairs) {
      if (!repulsion->acts(g)) continue;
      const SymTensor2 W = repulsion->stresslet(g);
      repulsionSum += W;
      out.perParticle[g.i] += (g.ai / (g.ai + g.aj)) * W;
      out.perParticle[g.j] += (g.aj / (g.ai + g.aj)) * W;
    }
  }
  if (const auto& lub = model.lubrication()) {
    const auto& coefficients = model.pairCoefficients();
    for (std::size_t k = 0; k < e.pairs.size(); ++k) {
      const PairGeometry& g = e.pairs[k];
      if (!lub->interacts(g)) continue;
      const PairStresslets Sc = lub->velocityStresslet(g, coefficients[k], pairSlice(e.velocityContact, g));
      const PairStresslets Sh = lub->velocityStresslet(g, coefficients[k], pairSlice(e.velocityUnitRate, g));
      const PairStresslets Se = lub->strainStresslet(g, coefficients[k]);
      stressletContact += Sc.onI + Sc.onJ;
      stressletUnit += Sh.onI + Sh.onJ + Se.onI + Se.onJ;
      out.perParticle[g.i] += Sc.onI + gdot * (Sh.onI + Se.onI);
      out.perParticle[g.j] += Sc.onJ + gdot * (Sh.onJ + Se.onJ);
    }
  }
  const Real inv = stressletToStress(area);
  for (SymTensor2& S : out.perParticle) S *= inv;
  out.contact = inv * contactSum;
  out.lubrication = inv * (stressletContact + gdot * stressletUnit);
  out.solvent = (2 * gdot) * unitShearRate();
  out.repulsion = inv * repulsionSum;
  out.rateIndependent = inv * (contactSum + stressletContact);
  if (model.repulsion()) out.rateIndependent += out.repulsion;
  out.unitRate = inv * stressletUnit + 2.0 * unitShearRate();
  out.total = out.rateIndependent + gdot * out.unitRate;
  return out;
}

}  // namespace shearjam
