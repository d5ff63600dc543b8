#pragma once
// Compressed sparse column matrix with 64-bit indices (SUNDIALS 6.4's sunindextype, KLU's klu_l_*).
#include <vector>

#include "shearjam/core/Types.hpp"

namespace shearjam::linalg {

struct CscMatrix {
  long rows = 0, cols = 0;
  std::vector<long> colPtr;  // size cols + 1
  std::vector<long> rowIdx;  // size nnz, sorted within each column
  std::vector<Real> values;  // size nnz
  long nonZeros() const { return static_cast<long>(rowIdx.size()); }
};

}  // namespace shearjam::linalg
