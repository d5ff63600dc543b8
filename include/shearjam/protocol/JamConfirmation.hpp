#pragma once
// Jamming is a state, not a crossing (model.md §6). The jamming root max(log(max|V|/v_th),
// log(|gdot|/gdot_th)) also falls through zero when gdot merely passes through zero while
// max|V| < v_th (a sigma = 0 stage, or a rate that flickers in sign before jamming). So a located
// jam is only a candidate: the stage ends when both thresholds have held after every accepted step
// over a confirmation window of `window` time units and at least kMinSteps steps; a candidate that
// fails in the window is counted as unconfirmed and the stage goes on.
//
// Plain data, so that it is part of the protocol's position and of checkpoints: a run resumed in
// the middle of a window confirms exactly as one that never stopped.
#include "shearjam/core/Types.hpp"

namespace shearjam {

struct JamConfirmation {
  enum class Verdict { Flowing, Pending, Confirmed, Rejected };
  static constexpr int kMinSteps = 3;

  bool pending = false;
  Real start = 0;    // time of the candidate
  int steps = 0;     // accepted steps since it
  long unconfirmed = 0;

  // A step ended at time t with both thresholds holding (jammedNow) or not; candidate: the root
  // (or the state) says a jam begins here.
  Verdict observe(Real window, Real t, bool jammedNow, bool candidate);
};

}  // namespace shearjam
