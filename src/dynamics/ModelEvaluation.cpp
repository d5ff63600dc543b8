// One evaluation of the stress-controlled model at a state y (model.md §5, in its order): one pass
// over the pairs for everything the solve needs (architecture.md, "One pass over the pairs"), both
// velocity solves, gdot from the imposed stress, then the state rates, the springs' in one pass.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "shearjam/core/Errors.hpp"
#include "shearjam/dynamics/DirectForces.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/dynamics/StressScale.hpp"

namespace shearjam {

void StressControlledModel::computeEvaluation(const Real* y, Evaluation& e, bool switchFunctions) {
  readState(y, e);
  const Real strainStressletXY = passOverPairs(y, e);
  solveVelocities(e);
  controlStress(e, strainStressletXY);
  computeParticleRates(y, e);
  computeSpringRates(y, e, switchFunctions);
  // NaN from a degenerate pair (coincident centres) or an overflowing solve: let CVODE cut the step.
  if (!e.rates.allFinite()) throw RecoverableError("the state rates are not finite");
}

// The positions and the strain at y (the memo key too).
void StressControlledModel::readState(const Real* y, Evaluation& e) const {
  const StateLayout& L = state_.layout();
  const Index N = L.particles, n = L.size();
  e.state.assign(y, y + n);
  e.position.resize(N);
  for (Index i = 0; i < N; ++i) e.position[i] = {y[L.x(i)], y[L.y(i)]};
  e.strain = y[L.strain()];
  for (Index i = 0; i < n; ++i)
    if (!std::isfinite(y[i])) throw RecoverableError("state is not finite");
}

void StressControlledModel::pairGeometryAt(const std::vector<Vec2>& positions, Real strain,
                                           std::vector<PairGeometry>& out) const {
  const auto& pairs = pairList_->pairs();
  out.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k)
    out[k] = makePairGeometry(box_, positions, scene_.radius, pairs[k], strain);
}

// The pass over the listed pairs before the solve, each pair's record once: its geometry (in its
// held phase while events are located), the lubrication gap functions (one log, two divisions), its
// block of R, its strain forcing R_FE:E_hat and that forcing's stresslet, and every direct term's
// force and stresslet, with F_c assembled from them. Returns the strain part of the stresslet's xy
// component. Each sum runs over the pairs in list order, as when each had its own loop, and F_c
// source by source (DirectForces.hpp): the sources after the contacts get a sweep of their own.
Real StressControlledModel::passOverPairs(const Real* y, Evaluation& e) {
  const Index unknowns = 3 * state_.layout().particles;
  const auto& list = pairList_->pairs();
  const Lubrication* lubrication = terms_.lubrication();
  const SpringView springs = state_.springView(y);
  e.pairs.resize(list.size());
  e.gapFunctions.assign(lubrication ? list.size() : 0, GapFunctions{});
  e.direct.pair.resize(list.size());
  e.direct.stressletSum.fill(SymTensor2{});
  e.directForce = Eigen::VectorXd::Zero(unknowns);
  e.strainForcing = Eigen::VectorXd::Zero(unknowns);
  resistance_.startAssembly();
  Real strainStressletXY = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    PairGeometry& g = e.pairs[k];
    g = makePairGeometry(box_, e.position, scene_.radius, list[k], e.strain);
    if (lockPhases_) g.lockedPhase = phases_.held()[k];
    if (lubrication && lubrication->interacts(g)) {
      const ResistanceCoefficients& c = coefficients_[k];
      const GapFunctions& f = e.gapFunctions[k] = lubrication->gapFunctions(g.reducedGap);
      resistance_.addPairBlock(k, g.i, g.j, lubrication->resistance(g, c, f));
      const PairVector forcing = lubrication->strainForcing(g, c, f);
      e.strainForcing.segment<3>(3 * g.i) += forcing.head<3>();
      e.strainForcing.segment<3>(3 * g.j) += forcing.tail<3>();
      const PairStresslets S = lubrication->strainStresslet(g, c, f);
      strainStressletXY += S.onI.xy + S.onJ.xy;
    }
    directForceOn(terms_, springs.of(g, k), e.direct.pair[k]);
    addDirectForce(g, e.direct.pair[k], StressSource::Contact, e.direct, e.directForce);
  }
  for (int s = static_cast<int>(StressSource::Contact) + 1; s < kStressSources; ++s) {
    const StressSource source = static_cast<StressSource>(s);
    if (!terms_.hasSource(source)) continue;
    for (std::size_t k = 0; k < list.size(); ++k)
      addDirectForce(e.pairs[k], e.direct.pair[k], source, e.direct, e.directForce);
  }
  return strainStressletXY;
}

// R once factorised at this configuration: V_c = R^-1 F_c and V_h = R^-1 R_FE:E_hat.
void StressControlledModel::solveVelocities(Evaluation& e) {
  const Index unknowns = 3 * state_.layout().particles;
  resistance_.factorize();
  if (terms_.lubrication()) {
    // Both right-hand sides in one solve: each pass over the factor serves the two.
    Eigen::Matrix<Real, Eigen::Dynamic, 2> forcing(unknowns, 2);
    forcing << e.directForce, e.strainForcing;
    resistance_.solveInPlace(forcing);
    e.velocityDirect = forcing.col(0);
    e.velocityUnitRate = forcing.col(1);
  } else {
    e.velocityDirect = e.directForce;
    resistance_.solveInPlace(e.velocityDirect);
    e.velocityUnitRate = Eigen::VectorXd::Zero(unknowns);  // no strain forcing without lubrication
  }
}

// Stress control (model.md §5): the shear rate at which the stress is the imposed one. The velocity
// stresslet's xy part follows from the symmetry E_hat : S_velocity(V) = -V . (R_FE : E_hat), so
// sigma_I and sigma_P need two dot products. The direct forces' W_xy is summed source by source.
void StressControlledModel::controlStress(Evaluation& e, Real strainStressletXY) const {
  Real directW = 0;
  for (const SymTensor2& W : e.direct.stressletSum) directW += W.xy;
  const Real toStress = stressletToStress(box_.area());
  e.imposedStress = imposedStress_;
  e.directStressXY = toStress * directW;
  e.rateIndependentStressXY = toStress * (directW - e.velocityDirect.dot(e.strainForcing));
  e.unitRateStressXY = 1 + toStress * (strainStressletXY - e.velocityUnitRate.dot(e.strainForcing));
  e.shearRate = (imposedStress_ - e.rateIndependentStressXY) / e.unitRateStressXY;
  e.velocity = e.velocityDirect + e.shearRate * e.velocityUnitRate;
}

// The rates of the positions, angles and strain: the non-affine velocity plus the affine flow.
void StressControlledModel::computeParticleRates(const Real* y, Evaluation& e) const {
  const StateLayout& L = state_.layout();
  e.rates.resize(L.size());
  e.maxNonaffineVelocity = 0;
  for (Index i = 0; i < L.particles; ++i) {
    const Real vx = e.velocity(3 * i), vy = e.velocity(3 * i + 1);
    e.maxNonaffineVelocity = std::max(e.maxNonaffineVelocity, std::hypot(vx, vy));
    e.rates(L.x(i)) = vx + e.shearRate * y[L.y(i)];
    e.rates(L.y(i)) = vy;
    e.rates(L.angle(i)) = e.velocity(3 * i + 2) - 0.5 * e.shearRate;
  }
  e.rates(L.strain()) = e.shearRate;
}

// The pass over the spring slots' pairs after the solve: the springs' rates (the spring term's
// state law: relaxing out of contact, the Coulomb rule in it) and, where the root functions ask
// (finite mu), each slot's two stick/slip switch functions.
void StressControlledModel::computeSpringRates(const Real* y, Evaluation& e, bool switches) const {
  e.slidingVelocity.clear();
  e.coneRate.clear();
  e.switchFunctionsFormed = switches;
  const TangentialSpringTerm* springs = terms_.springs();
  if (!springs) return;
  const StateLayout& L = state_.layout();
  const Real relax = springs->relaxationRate();
  for (Index s = 0; s < L.springCapacity; ++s) e.rates(L.spring(s)) = -relax * y[L.spring(s)];
  e.slidingVelocity.assign(e.pairs.size(), 0.0);
  e.coneRate.assign(e.pairs.size(), 0.0);
  const auto& slotOf = state_.slots().slotOf();
  // One loop for each case, so that the right-hand sides' (no switch functions) is the loop of
  // the spring rates alone: one shared loop that tested the flag per pair cost them 17 % more.
  const auto pass = [&](auto withSwitches) {
    for (std::size_t k = 0; k < e.pairs.size(); ++k) {
      const PairGeometry& g = e.pairs[k];
      const Index slot = slotOf[k];
      if (slot < 0) continue;
      const bool touching = NormalContact::inContact(g);
      if constexpr (!withSwitches) {
        if (!touching) continue;
      }
      const SpringMode mode = state_.mode(slot);
      if (touching) {
        PairVector pairRates;
        pairRates << e.rates.segment<3>(3 * g.i), e.rates.segment<3>(3 * g.j);
        const auto rate = springs->contactRate(g, mode, y[L.spring(slot)], pairRates, e.shearRate);
        e.slidingVelocity[k] = rate.slidingVelocity;
        e.coneRate[k] = rate.coneRate;
        e.rates(L.spring(slot)) = rate.rate;
      }
      if constexpr (withSwitches)
        events_.pairSwitchFunctions(g, mode, y[L.spring(slot)], e.slidingVelocity[k], e.coneRate[k],
                                    &e.switchFunctions[2 * slot]);
    }
  };
  if (switches) {
    events_.unlistedSwitchFunctions(e.switchFunctions);
    pass(std::true_type{});
  } else {
    pass(std::false_type{});
  }
}

// The switch functions of an evaluation formed without them (a right-hand side at the state the
// root functions now ask about): the same values, in a loop of their own.
void StressControlledModel::formSwitchFunctions(const Real* y, Evaluation& e) const {
  const StateLayout& L = state_.layout();
  events_.unlistedSwitchFunctions(e.switchFunctions);
  const auto& slotOf = state_.slots().slotOf();
  for (std::size_t k = 0; k < e.pairs.size(); ++k)
    if (const Index slot = slotOf[k]; slot >= 0)
      events_.pairSwitchFunctions(e.pairs[k], state_.mode(slot), y[L.spring(slot)], e.slidingVelocity[k],
                                  e.coneRate[k], &e.switchFunctions[2 * slot]);
  e.switchFunctionsFormed = true;
}

}  // namespace shearjam
