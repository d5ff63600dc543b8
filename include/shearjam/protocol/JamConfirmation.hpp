#pragma once
// Jamming is a state, not a crossing (model.md §6). The jamming root max(log(max|V|/v_th),
// log(|gdot|/gdot_th)) also falls through zero when gdot merely passes through zero while
// max|V| < v_th (a sigma = 0 stage, or a rate that flickers in sign before jamming). So a located
// jam is only a candidate: the stage ends when both thresholds have held after every accepted step
// over a confirmation window of `window` time units and at least kMinSteps steps; a candidate that
// fails in the window is counted as unconfirmed and the stage goes on.
#include "shearjam/core/Types.hpp"

namespace shearjam {

class JamConfirmation {
 public:
  enum class Verdict { Flowing, Pending, Confirmed, Rejected };
  static constexpr int kMinSteps = 3;

  explicit JamConfirmation(Real window) : window_(window) {}

  // A step ended at time t with both thresholds holding (jammedNow) or not; candidate: the root
  // (or the state) says a jam begins here.
  Verdict observe(Real t, bool jammedNow, bool candidate);
  long unconfirmed() const { return unconfirmed_; }
  bool pending() const { return pending_; }

 private:
  Real window_;
  bool pending_ = false;
  Real start_ = 0;
  int steps_ = 0;
  long unconfirmed_ = 0;
};

}  // namespace shearjam
