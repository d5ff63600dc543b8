#include "shearjam/dynamics/DirectForces.hpp"

#include "shearjam/dynamics/ActiveTerms.hpp"

namespace shearjam {

void sumDirectForces(const ActiveTerms& terms, const std::vector<PairGeometry>& pairs, const SpringView& springs,
                          DirectForces& out, Eigen::VectorXd& assembled) {
  out.pair.assign(pairs.size(), PairDirectForce{});
  out.stressletSum.fill(SymTensor2{});
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const PairGeometry& g = pairs[k];
    PairDirectForce& f = out.pair[k];
    const PairState p = springs.of(g, k);
    for (const auto& term : terms.direct()) {
      if (!term->acts(g)) continue;
      const int s = static_cast<int>(term->stressSource());
      const PairVector ft = term->force(p);
      f.total += ft;
      f.bySource[s] += ft;
      f.sources |= 1u << s;
    }
    for (int s = 0; s < kStressSources; ++s)
      if (f.sources >> s & 1u) f.stresslet[s] = sym(g.r, Vec2{f.bySource[s](0), f.bySource[s](1)});
  }
  // Sums source by source, each over the pairs in list order: the contacts' total is then the same
  // with or without other sources listed.
  for (int s = 0; s < kStressSources; ++s)
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const PairDirectForce& f = out.pair[k];
      if (!(f.sources >> s & 1u)) continue;
      assembled.segment<3>(3 * pairs[k].i) += f.bySource[s].head<3>();
      assembled.segment<3>(3 * pairs[k].j) += f.bySource[s].tail<3>();
      out.stressletSum[s] += f.stresslet[s];
    }
}

PairForceJacobian directForceJacobian(const ActiveTerms& terms, const PairState& p) {
  PairForceJacobian J;
  for (const auto& term : terms.direct())
    if (term->acts(p.geometry)) term->addJacobian(p, J);
  return J;
}

}  // namespace shearjam
