// The OdeSystem adapter: construction, the pair list and state layout's life cycle, and what the
// integrator calls (rates, Newton setup and solve, error weights, roots, the step hook). What one
// evaluation computes is in ModelEvaluation.cpp.
#include "shearjam/dynamics/StressControlledModel.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "shearjam/core/Errors.hpp"
#include "shearjam/dynamics/NewtonSystem.hpp"

namespace shearjam {

StressControlledModel::StressControlledModel(Scene scene)
    : scene_(std::move(scene)),
      box_(scene_.lx, scene_.ly),
      terms_(scene_),
      state_(static_cast<Index>(scene_.radius.size()), terms_.springs() != nullptr),
      events_(terms_.springs(), state_),
      resistance_(scene_.radius, terms_.lubrication() ? std::optional<Lubrication>(*terms_.lubrication()) : std::nullopt),
      newton_(std::make_unique<NewtonSystem>()) {
  if (scene_.radius.empty()) throw InputError("the scene has no particles");
  const Real smallestRadius = *std::min_element(scene_.radius.begin(), scene_.radius.end());
  pairList_ = std::make_unique<NeighbourList>(box_, scene_.radius, terms_.reducedRange(smallestRadius), scene_.skin);
  phases_ = ContactPhases(terms_.springs() ? terms_.springs()->law().rampWidth() : 0);
}

StressControlledModel::~StressControlledModel() = default;

std::vector<Real> StressControlledModel::makeState(const std::vector<Vec2>& positions,
                                                   const std::vector<Real>& angles, Real strain) {
  if (positions.size() != scene_.radius.size() || angles.size() != scene_.radius.size())
    throw InputError("configuration size does not match the number of particles");
  pairList_->build(positions, strain);
  state_.startSlots(pairList_->pairs().size());
  rebuildPairList(positions, strain);
  std::vector<Real> y = state_.initialState(positions, angles, strain);
  invalidate();
  return y;
}

void StressControlledModel::rebuildPairList(const std::vector<Vec2>& positions, Real strain) {
  pairList_->build(positions, strain);
  const auto& pairs = pairList_->pairs();
  state_.assignSlots(pairs);
  resistance_.setPattern(pairs);
  // The new list's phases are those of its gaps here (an accepted state, where the held phases
  // agree with the gaps of the old list).
  pairGeometryAt(positions, strain, scratchPairs_);
  phases_.reset(scratchPairs_);
  coefficients_.clear();
  if (terms_.lubrication()) {
    coefficients_.reserve(pairs.size());
    for (const PairIndex& p : pairs)
      coefficients_.push_back(ResistanceCoefficients::forRadii(scene_.radius[p.i], scene_.radius[p.j]));
  }
  ++patternVersion_;
  invalidate();
}

std::vector<Real> StressControlledModel::resizeState(const std::vector<Real>& y) {
  std::vector<Real> out = state_.grow(y, pairList_->pairs());
  ++patternVersion_;
  invalidate();
  return out;
}

void StressControlledModel::restoreSprings(const std::vector<SpringRecord>& records, std::vector<Real>& y) {
  state_.restore(records, pairList_->pairs(), y);
  invalidate();
}

bool StressControlledModel::cached(const Real* y) const {
  const Index n = size();
  return static_cast<Index>(cache_.state.size()) == n && std::memcmp(cache_.state.data(), y, sizeof(Real) * n) == 0;
}

const Evaluation& StressControlledModel::evaluate(const Real* y, bool switchFunctions) {
  const bool switches = switchFunctions && events_.locatesSwitches();
  if (cached(y)) {
    if (switches && !cache_.switchFunctionsFormed) formSwitchFunctions(y, cache_);
    return cache_;
  }
  try {
    computeEvaluation(y, cache_, switches);
  } catch (...) {
    // A failed evaluation leaves cache_ half written under y's key: the next evaluate(y) (the
    // failure diagnostic, a retry at the same state) would read stale or empty vectors.
    invalidate();
    throw;
  }
  return cache_;
}

void StressControlledModel::rhs(Real, const Real* y, Real* ydot) {
  const Evaluation& e = evaluate(y);
  std::copy(e.rates.data(), e.rates.data() + size(), ydot);
}

bool StressControlledModel::newtonSetup(Real, const Real* y, Real gamma, bool jacobianOk) {
  bool fresh = false;
  if (!jacobianOk || !newton_->hasLinearisation() || newton_->patternVersion() != patternVersion_) {
    newton_->linearise(view(), evaluate(y), patternVersion_);
    fresh = true;
  }
  newton_->factorize(gamma);
  return fresh;
}

void StressControlledModel::newtonSolve(Real* b) { newton_->solve(b); }

void StressControlledModel::errorWeights(const Real*, Real rtol, Real* w) const {
  fillErrorWeights(state_.layout(), scales_, scene_.radius, state_.slots(), box_.ly(), rtol, w);
}

Real StressControlledModel::displacementRate(const Real* y, const Real* ydot) const {
  // The explicit scheme's cap bounds how far anything moves relative to its neighbours in a step
  // (the paper's 1e-3 a): the non-affine motion, the springs (tangential displacements) and the
  // shear across the largest particle.
  const StateLayout& L = state_.layout();
  const Real gdot = ydot[L.strain()];
  const Real largestRadius = *std::max_element(scene_.radius.begin(), scene_.radius.end());
  Real rate = std::abs(gdot) * largestRadius;
  for (Index i = 0; i < L.particles; ++i)  // ydot_x = V_x + gdot y (as computeParticleRates builds it)
    rate = std::max(rate, std::hypot(ydot[L.x(i)] - gdot * y[L.y(i)], ydot[L.y(i)]));
  for (Index slot = 0; slot < L.springCapacity; ++slot) rate = std::max(rate, std::abs(ydot[L.spring(slot)]));
  return rate;
}

std::string StressControlledModel::describeComponent(Index i) const {
  const StateLayout& L = state_.layout();
  if (i == L.strain()) return "strain";
  if (i < 3 * L.particles) {
    static const char* const names[] = {"x", "y", "angle"};
    return std::string(names[i % 3]) + " of particle " + std::to_string(i / 3);
  }
  const Index slot = i - 3 * L.particles;
  const PairIndex owner = state_.slots().owner(slot);
  if (owner.i < 0) return "spring slot " + std::to_string(slot) + " (free)";
  return "spring slot " + std::to_string(slot) + " (pair " + std::to_string(owner.i) + "-" + std::to_string(owner.j) +
         (!state_.hasSprings() ? "" : springMode(slot) == SpringMode::Slide ? ", sliding" : ", sticking") + ")";
}

void StressControlledModel::roots(Real, const Real* y, const Real* trajectoryRate, Real* g) {
  const Evaluation& e = evaluate(y, /*switchFunctions=*/true);
  events_.rootValues(e, trajectoryRate ? trajectoryRate[layout().strain()] : e.shearRate, g);
}

bool StressControlledModel::applySpringRoots(const std::vector<int>& found, std::vector<Real>& y, Real rtol) {
  if (numRoots() == RootIndex::firstSpring) return false;
  const Evaluation e = evaluate(y.data());  // a copy: the edits of y invalidate the cache
  const bool changed = events_.applySpringRoots(found, e, y, rtol * scales_.spring);
  if (changed) invalidate();
  return changed;
}

integrate::StepRequest StressControlledModel::afterStep(Real, const Real* y) {
  integrate::StepRequest request;
  const Evaluation& e = evaluate(y);
  // Bound the step so that no pair separation changes by more than a quarter of the skin in one step.
  const Real speed = 2 * e.maxNonaffineVelocity + pairList_->maxListDistance() * std::abs(e.shearRate);
  if (speed > 0) request.maxStep = 0.25 * pairList_->skin() / speed;
  // Contact events since the last accepted state; with located events the right-hand side changes
  // with the phases, so CVODE restarts here (where the integrator has cut the step back to them).
  if (phases_.advance(e.pairs) && lockPhases_) {
    request.modesChanged = true;
    invalidate();
  }
  if (pairList_->skinUsed(e.position, e.strain) > 0.5) {
    // Slots freed by the rebuild forget their mode (StateStore::assignSlots).
    const std::vector<Vec2> positions = e.position;
    rebuildPairList(positions, y[state_.layout().strain()]);
  }
  return request;
}

void StressControlledModel::lockModes(bool on) {
  const TangentialSpringTerm* springs = terms_.springs();
  lockPhases_ = on && springs && !springs->finiteFriction();
  invalidate();
}

Real StressControlledModel::modeExcursion(const Real* y, Real rtol) {
  if (!lockPhases_) return 0;
  const Real ramp = terms_.springs()->law().rampWidth();
  const Real tolerance = rtol * (ramp > 0 ? ramp : scales_.position);
  // At a step's end the root functions have usually evaluated y already: its gaps are in the cache.
  // Inside the search for a crossing they are not, and only the geometry is computed.
  const std::vector<PairGeometry>* pairs = &cache_.pairs;
  if (!cached(y)) {
    const StateLayout& L = state_.layout();
    scratchPositions_.resize(L.particles);
    for (Index i = 0; i < L.particles; ++i) scratchPositions_[i] = {y[L.x(i)], y[L.y(i)]};
    pairGeometryAt(scratchPositions_, y[L.strain()], scratchPairs_);
    pairs = &scratchPairs_;
  }
  Real worst = -1e300;
  for (std::size_t k = 0; k < pairs->size(); ++k)
    worst = std::max(worst, phases_.excursion(phases_.held()[k], (*pairs)[k].gap));
  return worst / tolerance;
}

long StressControlledModel::factorizations() const {
  return resistance_.factorizations() + newton_->factorizations();
}

}  // namespace shearjam
