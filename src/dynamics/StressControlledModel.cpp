#include "shearjam/dynamics/StressControlledModel.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "shearjam/core/Errors.hpp"
#include "shearjam/dynamics/NewtonSystem.hpp"
#include "shearjam/dynamics/StressScale.hpp"

namespace shearjam {

// Relative step inside the Coulomb cone taken by a sliding contact that sticks again.
constexpr Real kStickMargin = 1e-3;

StressControlledModel::StressControlledModel(Scene scene)
    : scene_(std::move(scene)),
      box_(scene_.lx, scene_.ly),
      lubrication_(scene_.lubrication ? std::optional<Lubrication>(Lubrication(*scene_.lubrication))
                                      : std::nullopt),
      resistance_(scene_.radius, lubrication_),
      newton_(std::make_unique<NewtonSystem>()) {
  if (scene_.radius.empty()) throw InputError("the scene has no particles");
  if (scene_.contact) contact_.emplace(*scene_.contact);
  if (scene_.friction) {
    if (!scene_.contact) throw InputError("friction needs contacts");
    friction_.emplace(*scene_.friction, scene_.ly);
  }
  if (scene_.repulsion) repulsion_.emplace(*scene_.repulsion);
  Real range = lubrication_ ? lubrication_->parameters().cutoff : 0;
  // The list's range is in units of a pair's mean radius, the repulsion's is a gap in a: divided by
  // the smallest radius it covers every pair.
  if (repulsion_)
    range = std::max(range, repulsion_->range() / *std::min_element(scene_.radius.begin(), scene_.radius.end()));
  pairList_ = std::make_unique<NeighbourList>(box_, scene_.radius, range, scene_.skin);
  layout_.particles = static_cast<Index>(scene_.radius.size());
}

StressControlledModel::~StressControlledModel() = default;

std::vector<Real> StressControlledModel::makeState(const std::vector<Vec2>& positions,
                                                   const std::vector<Real>& angles, Real strain) {
  if (positions.size() != scene_.radius.size() || angles.size() != scene_.radius.size())
    throw InputError("configuration size does not match the number of particles");
  pairList_->build(positions, strain);
  if (friction_) {
    // Capacity about twice the current pair count (numerics.md), so rebuilds rarely run out.
    const Index capacity = std::max<Index>(16, 2 * static_cast<Index>(pairList_->pairs().size()));
    slots_ = SpringSlots(capacity);
    modes_.assign(capacity, SpringMode::Stick);
    layout_.springCapacity = capacity;
  }
  rebuildPairList(positions, strain);
  std::vector<Real> y(layout_.size(), 0.0);
  for (Index i = 0; i < layout_.particles; ++i) {
    y[layout_.x(i)] = positions[i].x;
    y[layout_.y(i)] = positions[i].y;
    y[layout_.angle(i)] = angles[i];
  }
  y[layout_.strain()] = strain;
  invalidate();
  return y;
}

void StressControlledModel::rebuildPairList(const std::vector<Vec2>& positions, Real strain) {
  pairList_->build(positions, strain);
  const auto& pairs = pairList_->pairs();
  if (friction_) needsResize_ = !slots_.assign(pairs);
  resistance_.setPattern(pairs);
  coefficients_.clear();
  if (lubrication_) {
    coefficients_.reserve(pairs.size());
    for (const PairIndex& p : pairs)
      coefficients_.push_back(ResistanceCoefficients::forRadii(scene_.radius[p.i], scene_.radius[p.j]));
  }
  ++patternVersion_;
  invalidate();
}

std::vector<Real> StressControlledModel::resizeState(const std::vector<Real>& y) {
  const Index oldCapacity = layout_.springCapacity;
  Index capacity = oldCapacity;
  while (true) {
    capacity = capacity * 3 / 2 + 16;
    slots_.grow(capacity);
    if (slots_.assign(pairList_->pairs())) break;
  }
  modes_.resize(capacity, SpringMode::Stick);
  StateLayout grown = layout_;
  grown.springCapacity = capacity;
  std::vector<Real> out(grown.size(), 0.0);
  std::copy(y.begin(), y.begin() + 3 * layout_.particles + oldCapacity, out.begin());
  out[grown.strain()] = y[layout_.strain()];
  layout_ = grown;
  needsResize_ = false;
  ++patternVersion_;
  invalidate();
  return out;
}

std::vector<StressControlledModel::SpringRecord> StressControlledModel::springRecords(const Real* y) const {
  std::vector<SpringRecord> out;
  for (Index slot = 0; slot < layout_.springCapacity; ++slot) {
    const PairIndex owner = slots_.owner(slot);
    if (owner.i >= 0) out.push_back({owner, y[layout_.spring(slot)], modes_[slot]});
  }
  return out;
}

void StressControlledModel::restoreSprings(const std::vector<SpringRecord>& records, std::vector<Real>& y) {
  const auto& pairs = pairList_->pairs();
  for (const SpringRecord& r : records) {
    const auto it = std::lower_bound(pairs.begin(), pairs.end(), r.pair);
    if (it == pairs.end() || !(*it == r.pair)) continue;
    const Index slot = slots_.slotOf()[it - pairs.begin()];
    if (slot < 0) continue;
    y[layout_.spring(slot)] = r.value;
    modes_[slot] = r.mode;
  }
  invalidate();
}

Real StressControlledModel::springValue(const Real* y, std::size_t pairIndex) const {
  if (!friction_) return 0;
  const Index slot = slots_.slotOf()[pairIndex];
  return slot >= 0 ? y[layout_.spring(slot)] : 0;
}

const Evaluation& StressControlledModel::evaluate(const Real* y) {
  const Index n = layout_.size();
  if (static_cast<Index>(cache_.state.size()) == n &&
      std::memcmp(cache_.state.data(), y, sizeof(Real) * n) == 0)
    return cache_;
  try {
    computeEvaluation(y, cache_);
  } catch (...) {
    // A failed evaluation leaves cache_ half written under y's key: the next evaluate(y) (the
    // failure diagnostic, a retry at the same state) would read stale or empty vectors.
    invalidate();
    throw;
  }
  return cache_;
}

// model.md §5, in its order: the pair geometry, the rate-independent forces and the unit-rate
// forcing, both velocity solves, gdot from the imposed stress, then the state rates.
void StressControlledModel::computeEvaluation(const Real* y, Evaluation& e) {
  readState(y, e);
  Real contactW = addContactForces(y, e);
  if (repulsion_) contactW += addRepulsionForces(e);
  const Real strainStressletXY = addStrainForcing(e);
  solveVelocities(e);
  controlStress(e, contactW, strainStressletXY);
  computeParticleRates(y, e);
  computeSpringRates(y, e);
  // NaN from a degenerate pair (coincident centres) or an overflowing solve: let CVODE cut the step.
  if (!e.rates.allFinite()) throw RecoverableError("the state rates are not finite");
}

// The positions, the strain and the listed pairs' geometry at y (the memo key too).
void StressControlledModel::readState(const Real* y, Evaluation& e) const {
  const Index N = layout_.particles, n = layout_.size();
  e.state.assign(y, y + n);
  e.position.resize(N);
  for (Index i = 0; i < N; ++i) e.position[i] = {y[layout_.x(i)], y[layout_.y(i)]};
  e.strain = y[layout_.strain()];
  for (Index i = 0; i < n; ++i)
    if (!std::isfinite(y[i])) throw RecoverableError("state is not finite");

  const auto& pairs = pairList_->pairs();
  e.pairs.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k)
    e.pairs[k] = makePairGeometry(box_, e.position, scene_.radius, pairs[k], e.strain);
}

// Rate-independent forces (contacts) into e.contactForce; returns their stress W_xy = sym(r_ij F_i^T)_xy
// summed over the contacts (model.md §5).
Real StressControlledModel::addContactForces(const Real* y, Evaluation& e) const {
  e.contactForce = Eigen::VectorXd::Zero(3 * layout_.particles);
  Real contactW = 0;
  if (!contact_) return contactW;
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const PairGeometry& g = e.pairs[k];
    if (!NormalContact::inContact(g)) continue;
    Vec2 F = contact_->forceOnI(g);
    PairVector f = PairVector::Zero();
    f(0) = F.x;
    f(1) = F.y;
    f(3) = -F.x;
    f(4) = -F.y;
    if (friction_) {
      const PairVector fs = friction_->force(g, springValue(y, k));
      f += fs;
      F += Vec2{fs(0), fs(1)};
    }
    e.contactForce.segment<3>(3 * g.i) += f.head<3>();
    e.contactForce.segment<3>(3 * g.j) += f.tail<3>();
    contactW += sym(g.r, F).xy;
  }
  return contactW;
}

// The repulsion's forces, rate independent as well, added to e.contactForce; returns their W_xy.
Real StressControlledModel::addRepulsionForces(Evaluation& e) const {
  Real W = 0;
  for (const PairGeometry& g : e.pairs) {
    if (!repulsion_->acts(g)) continue;
    const Vec2 F = repulsion_->forceOnI(g);
    e.contactForce.segment<2>(3 * g.i) += Eigen::Vector2d(F.x, F.y);
    e.contactForce.segment<2>(3 * g.j) -= Eigen::Vector2d(F.x, F.y);
    W += repulsion_->stresslet(g).xy;
  }
  return W;
}

// Unit-rate strain forcing R_FE:E_hat into e.strainForcing; returns the strain part of the
// stresslet's xy component.
Real StressControlledModel::addStrainForcing(Evaluation& e) const {
  e.strainForcing = Eigen::VectorXd::Zero(3 * layout_.particles);
  Real strainStressletXY = 0;
  if (!lubrication_) return strainStressletXY;
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const PairGeometry& g = e.pairs[k];
    if (!lubrication_->interacts(g)) continue;
    const PairVector f = lubrication_->strainForcing(g, coefficients_[k]);
    e.strainForcing.segment<3>(3 * g.i) += f.head<3>();
    e.strainForcing.segment<3>(3 * g.j) += f.tail<3>();
    const PairStresslets S = lubrication_->strainStresslet(g, coefficients_[k]);
    strainStressletXY += S.onI.xy + S.onJ.xy;
  }
  return strainStressletXY;
}

// R once factorised at this configuration: V_c = R^-1 F_c and V_h = R^-1 R_FE:E_hat.
void StressControlledModel::solveVelocities(Evaluation& e) {
  resistance_.assembleAndFactorize(e.pairs, coefficients_);
  if (lubrication_) {
    // Both right-hand sides in one solve: each pass over the factor serves the two.
    Eigen::Matrix<Real, Eigen::Dynamic, 2> forcing(3 * layout_.particles, 2);
    forcing << e.contactForce, e.strainForcing;
    resistance_.solveInPlace(forcing);
    e.velocityContact = forcing.col(0);
    e.velocityUnitRate = forcing.col(1);
  } else {
    e.velocityContact = e.contactForce;
    resistance_.solveInPlace(e.velocityContact);
    e.velocityUnitRate = Eigen::VectorXd::Zero(3 * layout_.particles);  // no strain forcing without lubrication
  }
}

// Stress control (model.md §5): the shear rate at which the stress is the imposed one. The velocity
// stresslet's xy part follows from the symmetry E_hat : S_velocity(V) = -V . (R_FE : E_hat), so
// sigma_I and sigma_P need two dot products.
void StressControlledModel::controlStress(Evaluation& e, Real contactW, Real strainStressletXY) const {
  const Real toStress = stressletToStress(box_.area());
  e.imposedStress = imposedStress_;
  e.contactStressXY = toStress * contactW;
  e.rateIndependentStressXY = toStress * (contactW - e.velocityContact.dot(e.strainForcing));
  e.unitRateStressXY = 1 + toStress * (strainStressletXY - e.velocityUnitRate.dot(e.strainForcing));
  e.shearRate = (imposedStress_ - e.rateIndependentStressXY) / e.unitRateStressXY;
  e.velocity = e.velocityContact + e.shearRate * e.velocityUnitRate;
}

// The rates of the positions, angles and strain: the non-affine velocity plus the affine flow.
void StressControlledModel::computeParticleRates(const Real* y, Evaluation& e) const {
  const Index N = layout_.particles;
  e.rates.resize(layout_.size());
  e.maxNonaffineVelocity = 0;
  for (Index i = 0; i < N; ++i) {
    const Real vx = e.velocity(3 * i), vy = e.velocity(3 * i + 1);
    e.maxNonaffineVelocity = std::max(e.maxNonaffineVelocity, std::hypot(vx, vy));
    e.rates(layout_.x(i)) = vx + e.shearRate * y[layout_.y(i)];
    e.rates(layout_.y(i)) = vy;
    e.rates(layout_.angle(i)) = e.velocity(3 * i + 2) - 0.5 * e.shearRate;
  }
  e.rates(layout_.strain()) = e.shearRate;
}

void StressControlledModel::computeSpringRates(const Real* y, Evaluation& e) const {
  e.slidingVelocity.clear();
  e.coneRate.clear();
  if (!friction_) return;
  const Real relax = 1 / friction_->parameters().relaxationTime;
  for (Index s = 0; s < layout_.springCapacity; ++s) e.rates(layout_.spring(s)) = -relax * y[layout_.spring(s)];
  e.slidingVelocity.assign(e.pairs.size(), 0.0);
  e.coneRate.assign(e.pairs.size(), 0.0);
  const auto& slotOf = slots_.slotOf();
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const PairGeometry& g = e.pairs[k];
    const Index slot = slotOf[k];
    if (slot < 0 || !NormalContact::inContact(g)) continue;
    PairVector pairRates;
    pairRates << e.rates.segment<3>(3 * g.i), e.rates.segment<3>(3 * g.j);
    const Real vt = friction_->slidingVelocity(g).apply(pairRates, e.shearRate);
    e.slidingVelocity[k] = vt;
    Real rate = vt;
    if (friction_->finiteFriction()) {
      const Real cone = friction_->coneRate(g, contact_->stiffness()).apply(pairRates, e.shearRate);
      e.coneRate[k] = cone;
      rate = TangentialSpring::springRate(modes_[slot], y[layout_.spring(slot)], vt, cone);
    }
    e.rates(layout_.spring(slot)) = rate;
  }
}

void StressControlledModel::rhs(Real, const Real* y, Real* ydot) {
  const Evaluation& e = evaluate(y);
  std::copy(e.rates.data(), e.rates.data() + layout_.size(), ydot);
}

bool StressControlledModel::newtonSetup(Real, const Real* y, Real gamma, bool jacobianOk) {
  bool fresh = false;
  if (!jacobianOk || !newton_->hasLinearisation() || newton_->patternVersion() != patternVersion_) {
    newton_->linearise(*this, evaluate(y), patternVersion_);
    fresh = true;
  }
  newton_->factorize(gamma);
  return fresh;
}

void StressControlledModel::newtonSolve(Real* b) { newton_->solve(b); }

void StressControlledModel::errorWeights(const Real*, Real rtol, Real* w) const {
  fillErrorWeights(layout_, scales_, scene_.radius, slots_, box_.ly(), rtol, w);
  springTolerance_ = rtol * scales_.spring;
}

Real StressControlledModel::displacementRate(const Real* y, const Real* ydot) const {
  // The explicit scheme's cap bounds how far anything moves relative to its neighbours in a step
  // (the paper's 1e-3 a): the non-affine motion, the springs (tangential displacements) and the
  // shear across the largest particle.
  const Real gdot = ydot[layout_.strain()];
  const Real largestRadius = *std::max_element(scene_.radius.begin(), scene_.radius.end());
  Real rate = std::abs(gdot) * largestRadius;
  for (Index i = 0; i < layout_.particles; ++i)  // ydot_x = V_x + gdot y (as computeEvaluation builds it)
    rate = std::max(rate, std::hypot(ydot[layout_.x(i)] - gdot * y[layout_.y(i)], ydot[layout_.y(i)]));
  for (Index slot = 0; slot < layout_.springCapacity; ++slot) rate = std::max(rate, std::abs(ydot[layout_.spring(slot)]));
  return rate;
}

std::string StressControlledModel::describeComponent(Index i) const {
  if (i == layout_.strain()) return "strain";
  if (i < 3 * layout_.particles) {
    static const char* const names[] = {"x", "y", "angle"};
    return std::string(names[i % 3]) + " of particle " + std::to_string(i / 3);
  }
  const Index slot = i - 3 * layout_.particles;
  const PairIndex owner = slots_.owner(slot);
  if (owner.i < 0) return "spring slot " + std::to_string(slot) + " (free)";
  return "spring slot " + std::to_string(slot) + " (pair " + std::to_string(owner.i) + "-" + std::to_string(owner.j) +
         (modes_.empty() ? "" : springMode(slot) == SpringMode::Slide ? ", sliding" : ", sticking") + ")";
}

Index StressControlledModel::numRoots() const {
  const bool springRoots = friction_ && friction_->finiteFriction();
  return RootIndex::firstSpring + (springRoots ? 2 * layout_.springCapacity : 0);
}

std::vector<int> StressControlledModel::rootDirections() const {
  std::vector<int> d(numRoots(), -1);
  d[RootIndex::strainLimit] = +1;
  return d;
}

void StressControlledModel::roots(Real, const Real* y, Real* g) {
  const Evaluation& e = evaluate(y);
  // Jammed when both max|V| < v_th and |gdot| < gdot_th: the larger of the two log-ratios falls
  // through zero (continuous, and log-scaled because both decay exponentially near jamming).
  auto logRatio = [](Real v, Real threshold) { return std::log(std::max(v, Real(1e-300)) / threshold); };
  g[RootIndex::jammed] = std::max(logRatio(e.maxNonaffineVelocity, roots_.velocityThreshold),
                                  logRatio(std::abs(e.shearRate), roots_.rateThreshold));
  g[RootIndex::strainLimit] = std::abs(e.strain - roots_.stageStartStrain) - roots_.maxStageStrain;
  if (numRoots() == RootIndex::firstSpring) return;
  // Stick/slip switches (model.md §4), two functions per slot. A sticking spring has the slip
  // function g = mu k_n (-h) - k_t |s| and the contact-onset function h; a sliding one the stick
  // function below (-1 out of contact, so that a sliding contact that opens sticks again). A free
  // slot sits at (-1, +1), which no owner or mode change turns into a spurious sign change.
  for (Index slot = 0; slot < layout_.springCapacity; ++slot) {
    g[RootIndex::firstSpring + 2 * slot] = -1;
    g[RootIndex::firstSpring + 2 * slot + 1] = slots_.owner(slot).i >= 0 ? -1 : 1;
  }
  const Real mu = friction_->parameters().friction, kt = friction_->parameters().stiffness;
  const auto& slotOf = slots_.slotOf();
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const Index slot = slotOf[k];
    if (slot < 0) continue;
    const Real s = y[layout_.spring(slot)];
    if (modes_[slot] == SpringMode::Stick) {
      g[RootIndex::firstSpring + 2 * slot] = mu * contact_->stiffness() * (-e.pairs[k].gap) - kt * std::abs(s);
      // At contact onset the cone has zero radius: g only touches zero there, from below, so it
      // cannot see a contact that forms sliding (its spring then grew far outside the cone and the
      // tangential force jumped at the next opening). The gap falling through zero can.
      g[RootIndex::firstSpring + 2 * slot + 1] = e.pairs[k].gap;
    } else if (NormalContact::inContact(e.pairs[k])) {
      // A sliding spring sticks again when v_t turns inwards faster than the cone moves: the kink
      // of the sliding rule, located here so that Newton never iterates across it.
      const Real sign = s >= 0 ? 1 : -1;
      g[RootIndex::firstSpring + 2 * slot + 1] = sign * e.slidingVelocity[k] - e.coneRate[k];
    }
  }
}

bool StressControlledModel::applySpringRoots(const std::vector<int>& found, std::vector<Real>& y) {
  if (numRoots() == RootIndex::firstSpring) return false;
  const Evaluation e = evaluate(y.data());
  const Real mu = friction_->parameters().friction, kt = friction_->parameters().stiffness;
  bool changed = false;
  const auto& slotOf = slots_.slotOf();
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const Index slot = slotOf[k];
    if (slot < 0) continue;
    if (found[RootIndex::firstSpring + 2 * slot + 1] != 0 && modes_[slot] == SpringMode::Slide &&
        !NormalContact::inContact(e.pairs[k])) {
      // A sliding contact opened (its stick function fell to -1): it sticks again, so that its
      // re-touch is an onset with its own check. Not a slip switch; the spring relaxes out of
      // contact. Modes change only here, when the protocol applies a step's roots.
      modes_[slot] = SpringMode::Stick;
      changed = true;
    } else if (found[RootIndex::firstSpring + 2 * slot + 1] != 0 && modes_[slot] == SpringMode::Stick) {
      // A contact forms. Its spring starts at s = 0 (model.md §4), on the degenerate cone; it slides
      // from the start when the surfaces move tangentially faster than the cone opens.
      const PairGeometry& g = e.pairs[k];
      PairVector pairRates;
      pairRates << e.rates.segment<3>(3 * g.i), e.rates.segment<3>(3 * g.j);
      const Real vt = friction_->slidingVelocity(g).apply(pairRates, e.shearRate);
      const Real cone = friction_->coneRate(g, contact_->stiffness()).apply(pairRates, e.shearRate);
      Real& s = y[layout_.spring(slot)];
      if (std::abs(vt) > cone) {
        modes_[slot] = SpringMode::Slide;
        ++slipSwitches_;
        // The sliding rule takes its direction from the sign of s.
        s = (vt >= 0 ? 1 : -1) * std::numeric_limits<Real>::min();
        changed = true;
      } else if (std::abs(s) > springTolerance_ || g.gap == 0) {
        // A spring left from an earlier contact is dropped. And CVODE cannot go on from a root
        // function that is exactly zero (the gap's last bit): restart there.
        s = 0;
        changed = true;
      }
    } else if (found[RootIndex::firstSpring + 2 * slot] != 0 && modes_[slot] == SpringMode::Stick) {
      modes_[slot] = SpringMode::Slide;
      ++slipSwitches_;
      // Put the spring exactly on the cone |k_t s| = mu F_n.
      Real& s = y[layout_.spring(slot)];
      s = (s >= 0 ? 1 : -1) * mu * contact_->normalForce(e.pairs[k]) / kt;
      changed = true;
    } else if (found[RootIndex::firstSpring + 2 * slot + 1] != 0 && modes_[slot] == SpringMode::Slide) {
      // Step just inside the cone, so that the sticking spring does not slip again at once
      // (without this margin contacts chattered between the modes without progress).
      modes_[slot] = SpringMode::Stick;
      y[layout_.spring(slot)] *= 1 - kStickMargin;
      changed = true;
    }
  }
  if (changed) invalidate();
  return changed;
}

integrate::StepRequest StressControlledModel::afterStep(Real, const Real* y) {
  integrate::StepRequest request;
  const Evaluation& e = evaluate(y);
  // Bound the step so that no pair separation changes by more than a quarter of the skin in one step.
  const Real speed = 2 * e.maxNonaffineVelocity + pairList_->maxListDistance() * std::abs(e.shearRate);
  if (speed > 0) request.maxStep = 0.25 * pairList_->skin() / speed;
  if (pairList_->skinUsed(e.position, e.strain) > 0.5) {
    const std::vector<Vec2> positions = e.position;
    rebuildPairList(positions, y[layout_.strain()]);
    // Slots freed by the rebuild forget their mode.
    for (Index s = 0; s < layout_.springCapacity; ++s)
      if (slots_.owner(s).i < 0 && !modes_.empty()) modes_[s] = SpringMode::Stick;
  }
  return request;
}

long StressControlledModel::factorizations() const {
  return resistance_.factorizations() + newton_->factorizations();
}


}  // namespace shearjam
