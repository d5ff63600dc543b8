#pragma once
// Stable map from listed pairs to spring slots of the state (numerics.md "State"). A pair keeps its
// slot across neighbour-list rebuilds while it stays listed; a pair that leaves the list frees its
// slot (its spring has relaxed to ~0 far out of contact, so the slot is reused without a restart).
#include <map>
#include <vector>

#include "shearjam/geometry/NeighbourList.hpp"

namespace shearjam {

class SpringSlots {
 public:
  explicit SpringSlots(Index capacity = 0) { grow(capacity); }

  // Assign slots for a new pair list. Returns false when capacity ran out (slotOf is then -1 for
  // the pairs left without a slot; grow() and assign again).
  bool assign(const std::vector<PairIndex>& pairs);
  void grow(Index capacity);

  Index capacity() const { return capacity_; }
  // Slot of pairs[k] of the last assign, aligned with that list.
  const std::vector<Index>& slotOf() const { return slotOf_; }
  // The pair a slot belongs to, or {-1, -1} when free.
  PairIndex owner(Index slot) const { return owner_[slot]; }

 private:
  Index capacity_ = 0;
  std::map<PairIndex, Index> slotByPair_;
  std::vector<PairIndex> owner_;
  std::vector<Index> freeSlots_;
  std::vector<Index> slotOf_;
};

}  // namespace shearjam
