#include "shearjam/dynamics/StressBreakdown.hpp"

#include "shearjam/dynamics/StressScale.hpp"

namespace shearjam {
namespace {

PairVector pairSlice(const Eigen::VectorXd& v, const PairGeometry& g) {
  PairVector out;
  out << v.segment<3>(3 * g.i), v.segment<3>(3 * g.j);
  return out;
}

}  // namespace

StressBreakdown computeStress(const ModelView& model, const Evaluation& e) {
  StressBreakdown out;
  const std::size_t N = e.position.size();
  out.perParticle.assign(N, SymTensor2{});
  const Real area = model.box.area();
  const Real gdot = e.shearRate;
  SymTensor2 stressletContact, stressletUnit;
  // The direct forces' stresslets W, as the evaluation formed them, source by source; each pair's W
  // is split between the two particles as a_i/(a_i+a_j) and a_j/(a_i+a_j) (model.md §5).
  for (int s = 0; s < kStressSources; ++s)
    for (std::size_t k = 0; k < e.pairs.size(); ++k) {
      const PairDirectForce& f = e.direct.pair[k];
      if (!f.actedOnBy(static_cast<StressSource>(s))) continue;
      const PairGeometry& g = e.pairs[k];
      out.perParticle[g.i] += (g.ai / (g.ai + g.aj)) * f.stresslet[s];
      out.perParticle[g.j] += (g.aj / (g.ai + g.aj)) * f.stresslet[s];
    }
  const SymTensor2& contactSum = e.direct.stressletSum[static_cast<int>(StressSource::Contact)];
  const SymTensor2& nonContactSum = e.direct.stressletSum[static_cast<int>(StressSource::NonContact)];
  if (const Lubrication* lub = model.terms.lubrication()) {
    const auto& coefficients = model.coefficients;
    for (std::size_t k = 0; k < e.pairs.size(); ++k) {
      const PairGeometry& g = e.pairs[k];
      if (!lub->interacts(g)) continue;
      // The gap functions of the evaluation's pass over the pairs.
      const GapFunctions& f = e.gapFunctions[k];
      const PairStresslets Sc = lub->velocityStresslet(g, coefficients[k], f, pairSlice(e.velocityDirect, g));
      const PairStresslets Sh = lub->velocityStresslet(g, coefficients[k], f, pairSlice(e.velocityUnitRate, g));
      const PairStresslets Se = lub->strainStresslet(g, coefficients[k], f);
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
  out.nonContact = inv * nonContactSum;
  out.rateIndependent = inv * (contactSum + stressletContact);
  if (model.terms.hasSource(StressSource::NonContact)) out.rateIndependent += out.nonContact;
  out.unitRate = inv * stressletUnit + 2.0 * unitShearRate();
  out.total = out.rateIndependent + gdot * out.unitRate;
  return out;
}

}  // namespace shearjam
