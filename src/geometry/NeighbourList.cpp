#include "shearjam/geometry/NeighbourList.hpp"

#include <algorithm>
#include <cmath>

#include "shearjam/core/Errors.hpp"

namespace shearjam {

NeighbourList::NeighbourList(const LeesEdwardsBox& box, std::vector<Real> radii, Real rangeFactor, Real skin)
    : box_(box), radii_(std::move(radii)), rangeFactor_(rangeFactor), skin_(skin) {
  const Real amax = radii_.empty() ? 1 : *std::max_element(radii_.begin(), radii_.end());
  maxListDistance_ = 2 * amax + rangeFactor_ * amax + skin_;
  // The minimum image is unique only while the list distance is below half the box.
  if (2 * maxListDistance_ >= std::min(box_.lx(), box_.ly()))
    throw InputError("box too small for the pair list: sides must exceed " +
                     std::to_string(2 * maxListDistance_) + " a (twice the list distance)");
}

bool NeighbourList::listed(Vec2 xi, Vec2 xj, int i, int j, Real strain) const {
  const Real ai = radii_[i], aj = radii_[j];
  const Real limit = ai + aj + rangeFactor_ * 0.5 * (ai + aj) + skin_;
  const Vec2 r = box_.separation(xi, xj, strain).r;
  return dot(r, r) < limit * limit;
}

std::vector<PairIndex> NeighbourList::bruteForce(const std::vector<Vec2>& x, Real strain) const {
  std::vector<PairIndex> out;
  const int n = static_cast<int>(x.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (listed(x[i], x[j], i, j, strain)) out.push_back({i, j});
  return out;
}

std::vector<PairIndex> NeighbourList::cellSearch(const std::vector<Vec2>& x, Real strain) const {
  // Cells at least one list distance wide, but no more cells than a few per particle: in a
  // dilute box (a configuration file's box may be huge) more cells only cost memory, and their
  // count would overflow an int.
  Real cx = box_.lx() / maxListDistance_, cy = box_.ly() / maxListDistance_;
  const Real maxCells = 4.0 * static_cast<Real>(x.size()) + 64;
  if (cx * cy > maxCells) {
    const Real shrink = std::sqrt(maxCells / (cx * cy));
    cx *= shrink;
    cy *= shrink;
  }
  if (!(cx >= 3 && cy >= 3)) return bruteForce(x, strain);
  const int nx = static_cast<int>(cx), ny = static_cast<int>(cy);
  const Real wx = box_.lx() / nx, wy = box_.ly() / ny;
  const int n = static_cast<int>(x.size());

  // Bucket particles by the cell of their primary-cell copy.
  std::vector<int> cellOf(n), cellStart(nx * ny + 1, 0), members(n);
  for (int i = 0; i < n; ++i) {
    const Vec2 w = box_.wrap(x[i], strain);
    const int cx = std::min(nx - 1, static_cast<int>(w.x / wx));
    const int cy = std::min(ny - 1, static_cast<int>(w.y / wy));
    cellOf[i] = cy * nx + cx;
    ++cellStart[cellOf[i] + 1];
  }
  for (int c = 0; c < nx * ny; ++c) cellStart[c + 1] += cellStart[c];
  std::vector<int> fill(cellStart.begin(), cellStart.end() - 1);
  for (int i = 0; i < n; ++i) members[fill[cellOf[i]]++] = i;

  const Real shiftCells = box_.shift(strain) / wx;
  auto modx = [nx](int c) { return ((c % nx) + nx) % nx; };
  std::vector<PairIndex> out;
  std::vector<int> neighbourCells;
  for (int cy = 0; cy < ny; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      neighbourCells.clear();
      for (int dy = -1; dy <= 1; ++dy) {
        int row = cy + dy;
        if (row >= 0 && row < ny) {
          for (int dx = -1; dx <= 1; ++dx) neighbourCells.push_back(row * nx + modx(cx + dx));
          continue;
        }
        // Across the sheared boundary the image row is displaced by +-shift (the image above the box
        // by +shift, the one below by -shift), so the window of three cell widths to search moves
        // by -+shift; four cells cover it at any shift.
        const Real offset = row < 0 ? shiftCells : -shiftCells;
        row = row < 0 ? ny - 1 : 0;
        const int first = static_cast<int>(std::floor(cx - 1 + offset));
        for (int k = 0; k < 4; ++k) neighbourCells.push_back(row * nx + modx(first + k));
      }
      std::sort(neighbourCells.begin(), neighbourCells.end());
      neighbourCells.erase(std::unique(neighbourCells.begin(), neighbourCells.end()), neighbourCells.end());
      const int self = cy * nx + cx;
      for (int a = cellStart[self]; a < cellStart[self + 1]; ++a) {
        const int i = members[a];
        for (int c : neighbourCells)
          for (int b = cellStart[c]; b < cellStart[c + 1]; ++b) {
            const int j = members[b];
            if (j > i && listed(x[i], x[j], i, j, strain)) out.push_back({i, j});
          }
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

void NeighbourList::build(const std::vector<Vec2>& x, Real strain) {
  pairs_ = cellSearch(x, strain);
  referencePositions_ = x;
  referenceStrain_ = strain;
  ++builds_;
}

Real NeighbourList::skinUsed(const std::vector<Vec2>& x, Real strain) const {
  // A listed pair's separation changes by D_j - D_i + dy_ij * dgamma, with D the displacement
  // relative to the affine motion of the reference position and |dy_ij| <= list distance.
  const Real dgamma = strain - referenceStrain_;
  Real maxD2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    Vec2 d = x[i] - referencePositions_[i];
    d.x -= referencePositions_[i].y * dgamma;
    maxD2 = std::max(maxD2, dot(d, d));
  }
  return (2 * std::sqrt(maxD2) + maxListDistance_ * std::abs(dgamma)) / skin_;
}

std::vector<ParameterDecl> pairListParameters() {
  return {realParameter("system", "skin", "a", "0.5", 0.05, 5, "pair-list skin", true)};
}

}  // namespace shearjam
