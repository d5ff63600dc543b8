#include "shearjam/analysis/TimeAverage.hpp"

#include <algorithm>
#include <stdexcept>

namespace shearjam {

void TimeAverage::add(Real time, Real value) {
  if (samples_ > 0) {
    if (time < lastTime_) throw std::invalid_argument("TimeAverage: samples must come in time order");
    integral_ += 0.5 * (value + lastValue_) * (time - lastTime_);
  } else {
    firstTime_ = time;
  }
  lastTime_ = time;
  lastValue_ = value;
  ++samples_;
}

std::optional<Real> TimeAverage::mean() const {
  if (samples_ == 0) return std::nullopt;
  const Real span = duration();
  return span > 0 ? integral_ / span : lastValue_;
}

std::optional<StageAverages> stageAverages(const std::vector<StageSampleRow>& rows) {
  if (rows.size() < 2 || !(rows.back().time > rows.front().time)) return std::nullopt;
  TimeAverage Z, sigma, P;
  StageAverages out;
  out.Zmin = rows.front().Z;
  for (const StageSampleRow& r : rows) {
    Z.add(r.time, r.Z);
    sigma.add(r.time, r.sigmaXY);
    P.add(r.time, r.pressure);
    out.Zmin = std::min(out.Zmin, r.Z);
  }
  out.samples = static_cast<int>(rows.size());
  out.duration = Z.duration();
  out.Z = *Z.mean();
  const Real meanP = *P.mean();
  out.sigmaXYoverP = meanP != 0 ? *sigma.mean() / meanP : 0;
  out.shearRate = (rows.back().strain - rows.front().strain) / out.duration;
  return out;
}

}  // namespace shearjam
