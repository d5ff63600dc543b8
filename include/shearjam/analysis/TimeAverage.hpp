#pragma once
// Time averages of a stage from its time series (paper Figs. 3b, 5b, 6b plot the time-averaged Z
// of unjammed runs). The integrator's samples are not evenly spaced in time (they are taken every
// few steps or strain increments, densely near jamming), so a plain mean over rows would weight
// the slow, nearly jammed stretches far less than the time they last: each quantity is integrated
// over time instead.
#include <optional>
#include <vector>

#include "shearjam/core/Types.hpp"

namespace shearjam {

// The trapezoidal time integral of a sampled quantity divided by the time it spans.
class TimeAverage {
 public:
  // Samples in non-decreasing time; std::invalid_argument otherwise.
  void add(Real time, Real value);
  bool empty() const { return samples_ == 0; }
  Real duration() const { return samples_ > 0 ? lastTime_ - firstTime_ : 0; }
  // The average; a single sample (or samples all at one time) averages to the last value.
  std::optional<Real> mean() const;

 private:
  int samples_ = 0;
  Real firstTime_ = 0, lastTime_ = 0, lastValue_ = 0, integral_ = 0;
};

// One row of a stage's time series, as far as the stage averages need it.
struct StageSampleRow {
  Real time = 0, strain = 0, Z = 0, sigmaXY = 0, pressure = 0;
};

struct StageAverages {
  Real duration = 0;
  Real Z = 0;              // time average of the non-rattler contact number
  Real sigmaXYoverP = 0;   // <sigma_xy> / <P>: P nearly vanishes at a stage's start, where the
                           // instantaneous ratio means nothing, so it is a ratio of time averages
  Real shearRate = 0;      // (strain at the end - at the start) / duration: exact, whatever the sampling
  Real Zmin = 0;           // the smallest sampled Z (the run's own Z_min looks at every step)
  int samples = 0;
};

// The averages over the rows of one stage (in time order); nullopt for fewer than two rows at
// distinct times.
std::optional<StageAverages> stageAverages(const std::vector<StageSampleRow>& rows);

}  // namespace shearjam
