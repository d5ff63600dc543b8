#include "shearjam/protocol/JamConfirmation.hpp"

namespace shearjam {

JamConfirmation::Verdict JamConfirmation::observe(Real t, bool jammedNow, bool candidate) {
  if (!pending_) {
    if (!candidate || !jammedNow) return Verdict::Flowing;
    pending_ = true;
    start_ = t;
    steps_ = 0;
    return window_ > 0 ? Verdict::Pending : Verdict::Confirmed;
  }
  if (!jammedNow) {
    pending_ = false;
    ++unconfirmed_;
    return Verdict::Rejected;
  }
  ++steps_;
  if (t - start_ >= window_ && steps_ >= kMinSteps) {
    pending_ = false;
    return Verdict::Confirmed;
  }
  return Verdict::Pending;
}

}  // namespace shearjam
