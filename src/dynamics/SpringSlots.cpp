#include "shearjam/dynamics/SpringSlots.hpp"

#include <algorithm>

namespace shearjam {

void SpringSlots::grow(Index capacity) {
  for (Index s = capacity_; s < capacity; ++s) {
    owner_.push_back({-1, -1});
    freeSlots_.push_back(s);
  }
  // Hand out low slots first so the layout stays compact and reproducible.
  std::sort(freeSlots_.begin(), freeSlots_.end(), std::greater<>());
  capacity_ = std::max(capacity_, capacity);
}

bool SpringSlots::assign(const std::vector<PairIndex>& pairs) {
  std::map<PairIndex, Index> next;
  // Keep the slots of pairs that are still listed; free the others.
  for (const PairIndex& p : pairs) {
    auto it = slotByPair_.find(p);
    if (it != slotByPair_.end()) next.emplace(p, it->second);
  }
  for (const auto& [p, slot] : slotByPair_)
    if (!next.count(p)) {
      owner_[slot] = {-1, -1};
      freeSlots_.push_back(slot);
    }
  std::sort(freeSlots_.begin(), freeSlots_.end(), std::greater<>());
  bool complete = true;
  slotOf_.assign(pairs.size(), -1);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    auto it = next.find(pairs[k]);
    if (it == next.end()) {
      if (freeSlots_.empty()) {
        complete = false;
        continue;
      }
      const Index slot = freeSlots_.back();
      freeSlots_.pop_back();
      owner_[slot] = pairs[k];
      it = next.emplace(pairs[k], slot).first;
    }
    slotOf_[k] = it->second;
  }
  slotByPair_ = std::move(next);
  return complete;
}

}  // namespace shearjam
