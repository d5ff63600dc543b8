#include "shearjam/dynamics/DirectForces.hpp"

#include "shearjam/dynamics/ActiveTerms.hpp"

namespace shearjam {

void directForceOn(const ActiveTerms& terms, const PairState& p, PairDirectForce& f) {
  const PairGeometry& g = p.geometry;
  f.total.setZero();
  for (PairVector& v : f.bySource) v.setZero();
  f.sources = 0;
  for (const auto& term : terms.direct()) {
    if (!term->acts(g)) continue;
    const int s = static_cast<int>(term->stressSource());
    const PairVector ft = term->force(p);
    f.total += ft;
    f.bySource[s] += ft;
    f.sources |= 1u << s;
  }
  for (int s = 0; s < kStressSources; ++s)
    f.stresslet[s] = f.sources >> s & 1u ? sym(g.r, Vec2{f.bySource[s](0), f.bySource[s](1)}) : SymTensor2{};
}

void addDirectForce(const PairGeometry& g, const PairDirectForce& f, StressSource source, DirectForces& out,
                    Eigen::VectorXd& assembled) {
  if (!f.actedOnBy(source)) return;
  const int s = static_cast<int>(source);
  assembled.segment<3>(3 * g.i) += f.bySource[s].head<3>();
  assembled.segment<3>(3 * g.j) += f.bySource[s].tail<3>();
  out.stressletSum[s] += f.stresslet[s];
}

PairForceJacobian directForceJacobian(const ActiveTerms& terms, const PairState& p) {
  PairForceJacobian J;
  for (const auto& term : terms.direct())
    if (term->acts(p.geometry)) term->addJacobian(p, J);
  return J;
}

}  // namespace shearjam
