#pragma once
// The strain at the last three accepted steps, for the jam test's second reading of the
// trajectory's rate: the secant over the last two steps.
//
// Why: a BDF step of order 1 can settle into a two-step cycle across a kink of the contact laws
// (the end of the engagement ramp): the strain goes +d, -d, +d at every step while the suspension
// stands still. The interpolant's derivative then reads +-d/h at every step (3.5e-8 against the
// 1e-8 threshold at k_n = 1500; docs/performance.md, "A two-step cycle at rest") and the jam was
// never confirmed: 1.5e5 steps of 4 t0. The secant over two steps reads the standing still. In a
// monotone approach to rest it is larger than the rate at the step's end, so the jam test, which
// takes the smaller of the two, decides there as before.
#include <array>
#include <cmath>
#include <optional>

#include "shearjam/core/Types.hpp"

namespace shearjam {

class RecentStrain {
 public:
  void clear() { count_ = 0; }
  void push(Real t, Real strain) {
    t_[0] = t_[1];
    t_[1] = t_[2];
    t_[2] = t;
    strain_[0] = strain_[1];
    strain_[1] = strain_[2];
    strain_[2] = strain;
    if (count_ < 3) ++count_;
  }
  // |strain_n - strain_{n-2}| / (t_n - t_{n-2}) once three steps are known; nullopt before.
  std::optional<Real> twoStepRate() const {
    if (count_ < 3 || !(t_[2] > t_[0])) return std::nullopt;
    return std::abs(strain_[2] - strain_[0]) / (t_[2] - t_[0]);
  }

 private:
  std::array<Real, 3> t_{}, strain_{};
  int count_ = 0;
};

}  // namespace shearjam
