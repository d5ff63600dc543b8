// Initial configurations (model.md §8): below jamming every surface gap is at least the minimum
// gap (no contact at t = 0), above it the overlap energy is at its minimum (the forces vanish);
// the same seed gives the same configuration, for both relaxations. Gaps and forces are checked
// over all N^2/2 pairs, independently of the neighbour list the relaxation uses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "shearjam/core/Errors.hpp"
#include "shearjam/geometry/LeesEdwardsBox.hpp"
#include "shearjam/geometry/RandomPacking.hpp"

namespace shearjam {
namespace {

struct AllPairs {
  Real minGap = std::numeric_limits<Real>::infinity();
  Real rmsForce = 0;  // of the unit-stiffness overlap repulsion of the real discs
};

AllPairs allPairs(const Packing& p) {
  const LeesEdwardsBox box(p.lx, p.ly);
  AllPairs out;
  std::vector<Vec2> force(p.position.size());
  for (std::size_t i = 0; i < p.position.size(); ++i)
    for (std::size_t j = i + 1; j < p.position.size(); ++j) {
      const Vec2 r = box.separation(p.position[i], p.position[j], 0).r;
      const Real gap = norm(r) - p.radius[i] - p.radius[j];
      out.minGap = std::min(out.minGap, gap);
      if (gap < 0) {
        force[j] += -gap * (r / norm(r));
        force[i] -= -gap * (r / norm(r));
      }
    }
  for (const Vec2& f : force) out.rmsForce += dot(f, f);
  out.rmsForce = std::sqrt(out.rmsForce / static_cast<Real>(force.size()));
  return out;
}

PackingSettings settings(int n, Real phi, unsigned long seed) {
  PackingSettings s;
  s.particles = n;
  s.areaFraction = phi;
  s.seed = seed;
  return s;
}

TEST(RandomPacking, BelowJammingEveryGapIsAtLeastTheMinimumGap) {
  for (Real phi : {0.5, 0.77, 0.80}) {
    SCOPED_TRACE("phi = " + std::to_string(phi));
    const PackingSettings s = settings(128, phi, 3);
    const Packing p = makeRandomPacking(s);
    EXPECT_TRUE(p.contactFree);
    EXPECT_EQ(p.gapReached, s.minGap);
    const AllPairs a = allPairs(p);
    EXPECT_GE(a.minGap, s.minGap);
    EXPECT_DOUBLE_EQ(p.minGap, a.minGap);
    EXPECT_EQ(p.maxOverlap, 0);
    EXPECT_EQ(packingStateName(p), "contact_free");
    // The placement itself overlapped: the relaxation did the work.
    EXPECT_LT(allPairs(placeAtRandom(s)).minGap, 0);
  }
}

TEST(RandomPacking, NearJammingTheGapIsHalvedButStaysPositive) {
  // At phi = 0.83 the discs inflated by g / 2 = 0.005 jam (measured: the packing settles for g / 2).
  const PackingSettings s = settings(128, 0.83, 1);
  const Packing p = makeRandomPacking(s);
  EXPECT_TRUE(p.contactFree);
  EXPECT_LT(p.gapReached, s.minGap);
  EXPECT_GE(p.gapReached, s.minGap / 64);
  EXPECT_EQ(std::exp2(std::round(std::log2(s.minGap / p.gapReached))), s.minGap / p.gapReached)
      << "the gap is g / 2^k";
  EXPECT_GE(allPairs(p).minGap, p.gapReached);
}

TEST(RandomPacking, AboveJammingTheOverlapEnergyIsAtItsMinimum) {
  const Packing p = makeRandomPacking(settings(64, 0.87, 2));
  EXPECT_FALSE(p.contactFree);
  EXPECT_EQ(packingStateName(p), "minimum_overlap");
  const AllPairs a = allPairs(p);
  EXPECT_LT(a.minGap, 0);
  EXPECT_DOUBLE_EQ(p.maxOverlap, -a.minGap);
  EXPECT_LT(a.rmsForce, 1e-11) << "not relaxed: the forces do not vanish";
}

TEST(RandomPacking, SameSeedSameConfigurationForBothRelaxations) {
  for (PackingRelaxation r : {PackingRelaxation::Fire, PackingRelaxation::Brownian}) {
    PackingSettings s = settings(48, 0.77, 7);
    s.relaxation = r;
    const Packing a = makeRandomPacking(s), b = makeRandomPacking(s);
    EXPECT_EQ(a.position.size(), b.position.size());
    for (std::size_t i = 0; i < a.position.size(); ++i) {
      EXPECT_EQ(a.position[i].x, b.position[i].x);
      EXPECT_EQ(a.position[i].y, b.position[i].y);
    }
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_TRUE(a.contactFree);
    EXPECT_GE(allPairs(a).minGap, s.minGap);
    s.seed = 8;
    const Packing c = makeRandomPacking(s);
    EXPECT_NE(c.position[0].x, a.position[0].x);
  }
}

TEST(RandomPacking, BrownianRelaxationCostsMoreSteps) {
  // model.md §8 compares the two; the choice of FIRE as the default rests on this.
  PackingSettings s = settings(128, 0.80, 1);
  const Packing fire = makeRandomPacking(s);
  s.relaxation = PackingRelaxation::Brownian;
  const Packing brownian = makeRandomPacking(s);
  EXPECT_TRUE(fire.contactFree);
  EXPECT_TRUE(brownian.contactFree);
  EXPECT_LT(5 * fire.iterations, brownian.iterations);
}

TEST(RandomPacking, BadMinimumGapIsRefused) {
  PackingSettings s = settings(8, 0.5, 1);
  s.minGap = 0;
  Packing p = placeAtRandom(s);
  EXPECT_THROW(relaxPacking(p, s), InputError);
}

}  // namespace
}  // namespace shearjam
