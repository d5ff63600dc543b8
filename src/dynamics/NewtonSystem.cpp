#include "shearjam/dynamics/NewtonSystem.hpp"

#include <algorithm>
#include <numeric>

#include "shearjam/dynamics/DirectForces.hpp"
#include "shearjam/dynamics/StressScale.hpp"

namespace shearjam {

void NewtonSystem::linearise(const ModelView& model, const Evaluation& e, long patternVersion) {
  const StateLayout& L = model.layout();
  const ActiveTerms& terms = model.terms;
  particles_ = L.particles;
  springs_ = L.springCapacity;
  n_ = L.size();
  shearRate_ = e.shearRate;
  patternVersion_ = patternVersion;
  const TangentialSpringTerm* springTerm = terms.springs();
  relaxationRate_ = springTerm ? springTerm->relaxationRate() : 0;
  freezeHydrodynamics(model, e, patternVersion);

  gradient_ = Eigen::VectorXd::Zero(n_);
  forceByStrain_ = Eigen::VectorXd::Zero(3 * particles_);
  contacts_.clear();
  springRows_.assign(springs_, SpringRow{});
  if (terms.direct().empty()) {
    linearised_ = true;
    return;
  }
  // d gdot / dy = -(d sigma_I / dy) / sigma_P, sigma_I = (6 pi / A)(W_xy - V_c . R_FE:E_hat).
  const Real rateByStresslet = -stressletToStress(model.box.area()) / e.unitRateStressXY;
  const SpringView springView = model.state.springView(e.state.data());
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const PairGeometry& g = e.pairs[k];
    const PairState p = springView.of(g, k);
    contacts_.push_back(contactBlock(g, directForceJacobian(terms, p), p.slot));
    if (e.direct.pair[k].actedOn()) {
      const PairVector& f = e.direct.pair[k].total;
      addRateGradient(L, e, g, contacts_.back(), Vec2{f(0), f(1)}, rateByStresslet);
      addForceByStrain(g, contacts_.back());
    }
    if (p.slot >= 0) springRows_[p.slot] = springRow(*springTerm, model, e, k, p.slot);
  }
  linearised_ = true;
}

// What the Newton matrix keeps frozen (NewtonSystem.hpp: dR/dy, d(R_FE)/dy, dsigma_P/dy are
// neglected): R itself and c = R_FE:E_hat + R u_hat with u_hat = (y_i, 0, -1/2) per particle.
void NewtonSystem::freezeHydrodynamics(const ModelView& model, const Evaluation& e, long patternVersion) {
  const StateLayout& L = model.layout();
  R_ = model.resistance.matrix();
  // R's order knows the pair graph only when lubrication puts the pairs into R; without it R is
  // block diagonal, and KLU orders the contact pattern itself.
  if (patternVersion != builtPatternVersion_)
    klu_.setOrdering(model.terms.lubrication() ? eliminationOrder(model.resistance.ordering()) : std::vector<long>{});
  Eigen::VectorXd uhat = Eigen::VectorXd::Zero(3 * particles_);
  for (Index i = 0; i < particles_; ++i) {
    uhat(3 * i) = e.state[L.y(i)];
    uhat(3 * i + 2) = -0.5;
  }
  c_ = e.strainForcing + R_ * uhat;
}

// The block of one listed pair, from the derivatives its acting terms gave (zero where nothing acts:
// the block is kept so that the pattern stays fixed).
NewtonSystem::ContactBlock NewtonSystem::contactBlock(const PairGeometry& g, const PairForceJacobian& J, Index slot) {
  ContactBlock b;
  b.i = g.i;
  b.j = g.j;
  b.ai = g.ai;
  b.aj = g.aj;
  b.slot = slot;
  b.J = J;
  return b;
}

// An acted-on pair's part of d gdot / dy = -(6 pi / (A sigma_P)) (dW_xy/dy - K^T V_h), with
// W_xy = (r_x F_y + r_y F_x) / 2 and V_h the unit-rate velocities (the bordered last row).
void NewtonSystem::addRateGradient(const StateLayout& L, const Evaluation& e, const PairGeometry& g,
                                   const ContactBlock& b, Vec2 force, Real rateByStresslet) {
  const Eigen::VectorXd& Vh = e.velocityUnitRate;
  const Eigen::Matrix2d& J = b.J.force;
  Eigen::RowVector2d dW(0.5 * force.y, 0.5 * force.x);
  dW += 0.5 * (g.r.x * J.row(1) + g.r.y * J.row(0));
  const Eigen::RowVector2d dVF =
      (Eigen::Vector2d(Vh(3 * g.i), Vh(3 * g.i + 1)) - Eigen::Vector2d(Vh(3 * g.j), Vh(3 * g.j + 1))).transpose() * J +
      (Vh(3 * g.i + 2) * g.ai + Vh(3 * g.j + 2) * g.aj) * b.J.torque;
  const Eigen::RowVector2d dr = rateByStresslet * (dW - dVF);
  gradient_(L.x(g.j)) += dr(0);
  gradient_(L.y(g.j)) += dr(1);
  gradient_(L.x(g.i)) -= dr(0);
  gradient_(L.y(g.i)) -= dr(1);
  gradient_(L.strain()) += g.byStrain.x * dr(0);
  if (b.slot >= 0) {
    const PairVector& dFds = b.J.bySpring;
    const Real dWds = 0.5 * (g.r.x * dFds(1) + g.r.y * dFds(0));
    PairVector vh;
    vh << Vh.segment<3>(3 * g.i), Vh.segment<3>(3 * g.j);
    gradient_(L.spring(b.slot)) += rateByStresslet * (dWds - vh.dot(dFds));
  }
}

// An acted-on pair's part of d F / d gamma, through the image shift dr/dgamma (along x).
void NewtonSystem::addForceByStrain(const PairGeometry& g, const ContactBlock& b) {
  const Eigen::Vector2d dFi = g.byStrain.x * b.J.force.col(0);
  forceByStrain_.segment<2>(3 * g.i) += dFi;
  forceByStrain_.segment<2>(3 * g.j) -= dFi;
  forceByStrain_(3 * g.i + 2) += g.byStrain.x * g.ai * b.J.torque(0);
  forceByStrain_(3 * g.j + 2) += g.byStrain.x * g.aj * b.J.torque(0);
}

// The spring row of slot `slot`, owned by listed pair k: out of contact it relaxes; in contact the
// spring term linearises its rate law at the pair's relative velocity.
NewtonSystem::SpringRow NewtonSystem::springRow(const TangentialSpringTerm& springs, const ModelView& model,
                                                const Evaluation& e, std::size_t k, Index slot) const {
  const StateLayout& L = model.layout();
  const PairGeometry& g = e.pairs[k];
  const bool touching = NormalContact::inContact(g);
  SpringRow row;
  row.i = g.i;
  row.j = g.j;
  row.followsVelocity = touching;
  if (!touching) return row;
  // Relative velocity of the pair w = dr/dt.
  const Vec2 w = model.box.separationRate(Vec2{e.rates(L.x(g.i)), e.rates(L.y(g.i))},
                                            Vec2{e.rates(L.x(g.j)), e.rates(L.y(g.j))}, g.image, e.shearRate);
  TangentialSpringTerm::ContactRate rate;
  rate.slidingVelocity = e.slidingVelocity[k];
  rate.coneRate = e.coneRate[k];
  const TangentialSpringTerm::LinearisedRate lin =
      springs.linearisedRate(g, model.state.mode(slot), e.state[L.spring(slot)], rate, w);
  row.row = lin.row;
  row.geometric = lin.geometric;
  row.byStrain = g.byStrain.x;
  return row;
}

template <class Emit>
void NewtonSystem::emitEntries(Real gamma, Emit&& emit) const {
  const Index np = 3 * particles_, strainCol = n_ - 1;
  // R, and the affine term -gamma gdot R D: column y_i gains -gamma gdot R[:, x_i].
  for (Index col = 0; col < R_.outerSize(); ++col)
    for (Eigen::SparseMatrix<Real>::InnerIterator it(R_, col); it; ++it) {
      emit(it.row(), col, it.value());
      if (col % 3 == 0) emit(it.row(), col + 1, -gamma * shearRate_ * it.value());
    }
  // -gamma K for every listed pair (explicit zeros out of contact keep the pattern fixed).
  for (const ContactBlock& b : contacts_) {
    const Index rows[2] = {3 * static_cast<Index>(b.i), 3 * static_cast<Index>(b.j)};
    const Real sign[2][2] = {{-1, 1}, {1, -1}};  // dF_a/dx_b for a, b in {i, j}
    for (int a = 0; a < 2; ++a)
      for (int c = 0; c < 2; ++c)
        for (int r = 0; r < 2; ++r)
          for (int q = 0; q < 2; ++q)
            emit(rows[a] + r, rows[c] + q, -gamma * sign[a][c] * b.J.force(r, q));
    // Torque rows (the engagement ramp): dT_a/dx_j = a_a tJ = -dT_a/dx_i for both a.
    const Real radius[2] = {b.ai, b.aj}, colSign[2] = {-1, 1};
    for (int a = 0; a < 2; ++a)
      for (int c = 0; c < 2; ++c)
        for (int q = 0; q < 2; ++q)
          emit(rows[a] + 2, rows[c] + q, -gamma * colSign[c] * radius[a] * b.J.torque(q));
    if (b.slot >= 0)
      for (int a = 0; a < 2; ++a)
        for (int r = 0; r < 3; ++r) emit(rows[a] + r, np + b.slot, -gamma * b.J.bySpring(3 * a + r));
  }
  // Spring rows.
  for (Index s = 0; s < springs_; ++s) {
    const SpringRow& row = springRows_[s];
    emit(np + s, np + s, row.followsVelocity ? 1.0 : 1.0 + gamma * relaxationRate_);
    if (row.i < 0) continue;
    const Index cols[2] = {3 * static_cast<Index>(row.i), 3 * static_cast<Index>(row.j)};
    for (int a = 0; a < 2; ++a)
      for (int r = 0; r < 3; ++r)
        emit(np + s, cols[a] + r, row.followsVelocity ? -row.row.onParticles(3 * a + r) : 0.0);
    // -gamma Q, Q = (dP/dr) dy/dt acting through r_ij = x_j - x_i (+ gamma dr_ij/dgamma).
    for (int q = 0; q < 2; ++q) {
      emit(np + s, cols[1] + q, -gamma * row.geometric(q));
      emit(np + s, cols[0] + q, gamma * row.geometric(q));
    }
  }
  // Dense strain column and row (the stress coupling).
  for (Index r = 0; r < np; ++r) emit(r, strainCol, -(gamma * forceByStrain_(r) + c_(r)));
  for (Index s = 0; s < springs_; ++s) {
    const SpringRow& row = springRows_[s];
    const Real geometric = -gamma * row.byStrain * row.geometric(0);
    emit(np + s, strainCol, row.followsVelocity ? -row.row.onStrain + geometric : 0.0);
  }
  for (Index col = 0; col < strainCol; ++col) emit(strainCol, col, -gamma * gradient_(col));
  emit(strainCol, strainCol, 1 - gamma * gradient_(strainCol));
}

// KLU's fill-reducing order for the Newton matrix, from R's (nested dissection on the particle
// graph, which AMD on the scalar matrix does not match: 1.3-1.7x the operations): the spring rows
// first (each couples only its pair's two particles, already coupled through R, so eliminating
// them creates no fill), then the particles in R's order, three unknowns each, then the strain,
// whose row and column are dense.
std::vector<long> NewtonSystem::eliminationOrder(const std::vector<int>& particleOrder) const {
  std::vector<long> order;
  order.reserve(n_);
  for (Index s = 0; s < springs_; ++s) order.push_back(3 * particles_ + s);
  for (int p : particleOrder)
    for (int c = 0; c < 3; ++c) order.push_back(3 * p + c);
  order.push_back(n_ - 1);
  return order;
}

void NewtonSystem::buildPattern() {
  std::vector<std::pair<long, long>> entries;  // (col, row)
  emitEntries(1.0, [&](Index r, Index c, Real) { entries.emplace_back(c, r); });
  std::vector<std::size_t> order(entries.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return entries[a] < entries[b]; });
  matrix_ = linalg::CscMatrix{};
  matrix_.rows = matrix_.cols = n_;
  matrix_.colPtr.assign(n_ + 1, 0);
  entryPosition_.assign(entries.size(), 0);
  std::pair<long, long> last{-1, -1};
  for (std::size_t k : order) {
    if (entries[k] != last) {
      matrix_.rowIdx.push_back(entries[k].second);
      ++matrix_.colPtr[entries[k].first + 1];
      last = entries[k];
    }
    entryPosition_[k] = static_cast<Index>(matrix_.rowIdx.size()) - 1;
  }
  for (Index c = 0; c < n_; ++c) matrix_.colPtr[c + 1] += matrix_.colPtr[c];
  matrix_.values.assign(matrix_.rowIdx.size(), 0.0);
  klu_.forgetPattern();
  builtPatternVersion_ = patternVersion_;
}

void NewtonSystem::factorize(Real gamma) {
  if (builtPatternVersion_ != patternVersion_ || matrix_.cols != n_) buildPattern();
  std::fill(matrix_.values.begin(), matrix_.values.end(), 0.0);
  std::size_t k = 0;
  emitEntries(gamma, [&](Index, Index, Real v) { matrix_.values[entryPosition_[k++]] += v; });
  klu_.factor(matrix_);
}

void NewtonSystem::solve(Real* b) {
  const Index np = 3 * particles_;
  const Real bStrain = b[n_ - 1];
  Eigen::Map<Eigen::VectorXd> bp(b, np);
  const Eigen::VectorXd bpOld = bp;
  // Spring rows first: they need the untransformed particle part.
  for (Index s = 0; s < springs_; ++s) {
    const SpringRow& row = springRows_[s];
    if (!row.followsVelocity) continue;
    PairVector pb;
    pb << bpOld.segment<3>(3 * row.i), bpOld.segment<3>(3 * row.j);
    b[np + s] -= row.row.apply(pb, bStrain);
  }
  bp = R_ * bpOld - c_ * bStrain;
  klu_.solve(b);
}

}  // namespace shearjam
