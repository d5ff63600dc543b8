#pragma once
// Pair-local vectors and matrices: the 6 unknowns (u_x, u_y, omega) of i then j.
#include <Eigen/Core>

#include "shearjam/core/Types.hpp"

namespace shearjam {

using PairVector = Eigen::Matrix<Real, 6, 1>;
using PairMatrix = Eigen::Matrix<Real, 6, 6>;

}  // namespace shearjam
