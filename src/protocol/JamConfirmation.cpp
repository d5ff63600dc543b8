#include "shearjam/protocol/JamConfirmation.hpp"

namespace shearjam {

JamConfirmation::Verdict JamConfirmation::observe(Real window, Real t, bool jammedNow, bool candidate) {
  if (!pending) {
    if (!candidate || !jammedNow) return Verdict::Flowing;
    pending = true;
    start = t;
    steps = 0;
    return window > 0 ? Verdict::Pending : Verdict::Confirmed;
  }
  if (!jammedNow) {
    pending = false;
    ++unconfirmed;
    return Verdict::Rejected;
  }
  ++steps;
  if (t - start >= window && steps >= kMinSteps) {
    pending = false;
    return Verdict::Confirmed;
  }
  return Verdict::Pending;
}

}  // namespace shearjam
