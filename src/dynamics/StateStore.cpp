#include "shearjam/dynamics/StateStore.hpp"

#include <algorithm>

namespace shearjam {

StateStore::StateStore(Index particles, bool springs) : springs_(springs) { layout_.particles = particles; }

void StateStore::startSlots(std::size_t pairCount) {
  if (!springs_) return;
  const Index capacity = std::max<Index>(16, 2 * static_cast<Index>(pairCount));
  slots_ = SpringSlots(capacity);
  modes_.assign(capacity, SpringMode::Stick);
  layout_.springCapacity = capacity;
}

void StateStore::assignSlots(const std::vector<PairIndex>& pairs) {
  if (!springs_) return;
  needsResize_ = !slots_.assign(pairs);
  for (Index s = 0; s < layout_.springCapacity; ++s)
    if (slots_.owner(s).i < 0) modes_[s] = SpringMode::Stick;
}

std::vector<Real> StateStore::grow(const std::vector<Real>& y, const std::vector<PairIndex>& pairs) {
  const Index oldCapacity = layout_.springCapacity;
  Index capacity = oldCapacity;
  while (true) {
    capacity = capacity * 3 / 2 + 16;
    slots_.grow(capacity);
    if (slots_.assign(pairs)) break;
  }
  modes_.resize(capacity, SpringMode::Stick);
  StateLayout grown = layout_;
  grown.springCapacity = capacity;
  std::vector<Real> out(grown.size(), 0.0);
  std::copy(y.begin(), y.begin() + 3 * layout_.particles + oldCapacity, out.begin());
  out[grown.strain()] = y[layout_.strain()];
  layout_ = grown;
  needsResize_ = false;
  return out;
}

std::vector<Real> StateStore::initialState(const std::vector<Vec2>& positions, const std::vector<Real>& angles,
                                           Real strain) const {
  std::vector<Real> y(layout_.size(), 0.0);
  for (Index i = 0; i < layout_.particles; ++i) {
    y[layout_.x(i)] = positions[i].x;
    y[layout_.y(i)] = positions[i].y;
    y[layout_.angle(i)] = angles[i];
  }
  y[layout_.strain()] = strain;
  return y;
}

std::vector<SpringRecord> StateStore::records(const Real* y) const {
  std::vector<SpringRecord> out;
  for (Index slot = 0; slot < layout_.springCapacity; ++slot) {
    const PairIndex owner = slots_.owner(slot);
    if (owner.i >= 0) out.push_back({owner, y[layout_.spring(slot)], modes_[slot]});
  }
  return out;
}

void StateStore::restore(const std::vector<SpringRecord>& records, const std::vector<PairIndex>& pairs,
                         std::vector<Real>& y) {
  for (const SpringRecord& r : records) {
    const auto it = std::lower_bound(pairs.begin(), pairs.end(), r.pair);
    if (it == pairs.end() || !(*it == r.pair)) continue;
    const Index slot = slots_.slotOf()[it - pairs.begin()];
    if (slot < 0) continue;
    y[layout_.spring(slot)] = r.value;
    modes_[slot] = r.mode;
  }
}

SpringView StateStore::springView(const Real* y) const {
  if (!springs_) return {};
  return {&slots_.slotOf(), y + layout_.spring(0)};
}

}  // namespace shearjam
