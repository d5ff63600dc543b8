// The analysis on hand-built contact networks, where the answer is known by counting: rattler
// removal (one pass and cascades, the frictional rule of 2 contacts and the d + 1 = 3 rule), Z over
// non-rattlers, stressed particles and the orientation histogram of their contacts, and time
// averages over unevenly spaced samples.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "shearjam/analysis/Rattlers.hpp"
#include "shearjam/analysis/StressedNetwork.hpp"
#include "shearjam/analysis/TimeAverage.hpp"

namespace shearjam {
namespace {

std::vector<PairIndex> chain(int n) {
  std::vector<PairIndex> c;
  for (int i = 0; i + 1 < n; ++i) c.push_back({i, i + 1});
  return c;
}

std::vector<PairIndex> ring(int first, int n) {
  std::vector<PairIndex> c;
  for (int k = 0; k < n; ++k) c.push_back({first + k, first + (k + 1) % n});
  return c;
}

TEST(Rattlers, ChainUnravelsFromItsEnds) {
  // Each end has one contact; removing it leaves the next particle with one: nothing survives.
  const ContactCount c = countContacts(5, chain(5), 2);
  EXPECT_EQ(c.rattlers, 5);
  EXPECT_EQ(c.contacts, 0);
  EXPECT_EQ(c.Z, 0);
  for (bool removed : c.contactRemoved) EXPECT_TRUE(removed);
}

TEST(Rattlers, DimerIsTwoRattlers) {
  const ContactCount c = countContacts(2, {{0, 1}}, 2);
  EXPECT_EQ(c.rattlers, 2);
  EXPECT_EQ(c.Z, 0);
}

TEST(Rattlers, TriangleSurvivesTheFrictionalRuleOnly) {
  const std::vector<PairIndex> t = ring(0, 3);
  const ContactCount frictional = countContacts(3, t, 2);
  EXPECT_EQ(frictional.rattlers, 0);
  EXPECT_EQ(frictional.contacts, 3);
  EXPECT_DOUBLE_EQ(frictional.Z, 2.0);  // 2 * 3 contacts / 3 particles
  const ContactCount frictionless = countContacts(3, t, 3);
  EXPECT_EQ(frictionless.rattlers, 3);
  EXPECT_EQ(frictionless.Z, 0);
}

TEST(Rattlers, TailOfATriangleIsRemovedByCascade) {
  // Triangle 0-1-2 with a tail 2-3-4: 4 goes first, then 3 (one contact left); 2 keeps two.
  std::vector<PairIndex> c = ring(0, 3);
  c.push_back({2, 3});
  c.push_back({3, 4});
  const ContactCount r = countContacts(5, c, 2);
  EXPECT_EQ(r.rattlers, 2);
  EXPECT_TRUE(r.rattler[3]);
  EXPECT_TRUE(r.rattler[4]);
  EXPECT_FALSE(r.rattler[2]);
  EXPECT_EQ(r.contacts, 3);
  EXPECT_DOUBLE_EQ(r.Z, 2.0);
  EXPECT_EQ(r.contactRemoved, (std::vector<bool>{false, false, false, true, true}));
}

// A wheel: a hexagonal cage 1..6 around a centre 0 touching all six (every cage particle has three
// contacts). Particle 7 sits in a gap of the cage touching 1 and 2; particle 8 touches only 7.
std::vector<PairIndex> cageWithRattlers() {
  std::vector<PairIndex> c = ring(1, 6);
  for (int k = 1; k <= 6; ++k) c.push_back({0, k});
  c.push_back({7, 1});
  c.push_back({7, 2});
  c.push_back({8, 7});
  return c;
}

TEST(Rattlers, RattlerInACageFrictionalRule) {
  // 8 has one contact and goes; then 7 keeps two (1 and 2) and stays.
  const ContactCount r = countContacts(10, cageWithRattlers(), 2);  // particle 9 touches nothing
  EXPECT_EQ(r.rattlers, 2);
  EXPECT_TRUE(r.rattler[8]);
  EXPECT_TRUE(r.rattler[9]);
  EXPECT_FALSE(r.rattler[7]);
  EXPECT_EQ(r.contacts, 14);
  EXPECT_DOUBLE_EQ(r.Z, 2.0 * 14 / 8);
}

TEST(Rattlers, RattlerInACageFrictionlessRule) {
  // With 3 contacts needed, 8 goes, then 7 (two left); cage particles 1 and 2 still have three.
  const ContactCount r = countContacts(10, cageWithRattlers(), 3);
  EXPECT_EQ(r.rattlers, 3);
  EXPECT_TRUE(r.rattler[7]);
  EXPECT_TRUE(r.rattler[8]);
  EXPECT_TRUE(r.rattler[9]);
  EXPECT_EQ(r.contacts, 12);
  EXPECT_DOUBLE_EQ(r.Z, 2.0 * 12 / 7);
  EXPECT_EQ(std::count(r.contactRemoved.begin(), r.contactRemoved.end(), true), 3);
}

TEST(Rattlers, TheRunsUseTheFrictionalRuleForEveryFriction) { EXPECT_EQ(kRattlerMinContacts, 2); }

TEST(StressedNetwork, OrientationBinsCoverZeroToPi) {
  const auto dir = [](double degrees) { return Vec2{std::cos(degrees * M_PI / 180), std::sin(degrees * M_PI / 180)}; };
  EXPECT_EQ(orientationBin({1, 0}), 0);
  EXPECT_EQ(orientationBin({-1, 0}), 0);   // the same direction as (1, 0): atan2 gives pi here
  EXPECT_EQ(orientationBin({-1, -0.0}), 0);
  EXPECT_EQ(orientationBin({0, 1}), 18);
  EXPECT_EQ(orientationBin({0, -1}), 18);
  EXPECT_EQ(orientationBin(dir(4.9)), 0);
  EXPECT_EQ(orientationBin(dir(5.1)), 1);
  EXPECT_EQ(orientationBin(dir(45.1)), 9);
  EXPECT_EQ(orientationBin(dir(-44.9)), 27);  // 135.1 degrees
  EXPECT_EQ(orientationBin(dir(179.9)), 35);
  EXPECT_EQ(orientationBin(dir(-0.1)), 35);
}

TEST(StressedNetwork, OnlyContactsBetweenStressedParticlesAreCounted) {
  // Particles 2 and 3 are above the mean pressure, 0 and 1 below; of the four contacts only
  // 2-3 (twice, with two normals) joins two stressed particles.
  const std::vector<Real> pressure{0.5, 1, 4, 4.5};  // mean (0.5 + 1 + 4 + 4.5) / 4 = 2.5
  const std::vector<PairIndex> contacts{{2, 3}, {0, 2}, {1, 3}, {3, 2}};
  const std::vector<Vec2> normals{{0, 1}, {1, 0}, {1, 0}, {std::cos(0.3), std::sin(0.3)}};
  const StressedNetwork net = findStressedNetwork(pressure, contacts, normals);
  EXPECT_EQ(net.stressed, (std::vector<bool>{false, false, true, true}));
  EXPECT_EQ(net.stressedParticles, 2);
  EXPECT_EQ(net.stressedContacts, 2);
  EXPECT_EQ(net.orientationHistogram[18], 1);
  EXPECT_EQ(net.orientationHistogram[static_cast<int>(0.3 / M_PI * 36)], 1);
  EXPECT_EQ(std::accumulate(net.orientationHistogram.begin(), net.orientationHistogram.end(), 0), 2);
}

TEST(StressedNetwork, ParticleAtTheMeanIsNotStressed) {
  const StressedNetwork net = findStressedNetwork({1, 2, 3}, {{0, 2}}, {{0, 1}});
  EXPECT_EQ(net.stressed, (std::vector<bool>{false, false, true}));
  EXPECT_EQ(net.stressedContacts, 0);
}

TEST(TimeAverage, LinearQuantityOnUnevenSamplesIsExact) {
  TimeAverage a;
  for (double t : {0.0, 0.001, 0.002, 0.5, 3.0, 10.0}) a.add(t, 2 + 3 * t);
  ASSERT_TRUE(a.mean().has_value());
  EXPECT_NEAR(*a.mean(), 2 + 3 * 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(a.duration(), 10.0);
}

TEST(TimeAverage, DenseSamplesDoNotOutweighLongStretches) {
  // Z = 3 for one time unit sampled eleven times, then Z = 1 for nine units sampled twice: the time
  // average is (3 * 1 + 1 * 9) / 10 up to the short ramp between the two, the row mean is 2.7.
  TimeAverage a;
  for (int k = 0; k <= 10; ++k) a.add(0.1 * k, 3);
  a.add(1.0001, 1);
  a.add(10, 1);
  EXPECT_NEAR(*a.mean(), (3.0 + 0.5 * (3 + 1) * 0.0001 + 1 * (10 - 1.0001)) / 10, 1e-12);
  EXPECT_NEAR(*a.mean(), 1.2, 1e-4);
}

TEST(TimeAverage, SamplesOutOfOrderAreRefused) {
  TimeAverage a;
  a.add(1, 0);
  EXPECT_THROW(a.add(0.5, 0), std::invalid_argument);
  EXPECT_FALSE(TimeAverage().mean().has_value());
}

TEST(StageAverages, RatioOfAveragesAndExactShearRate) {
  // sigma_xy = 1 throughout; P = 1 for t in [0, 1], 3 for t in [1, 3] (a ramp between): <P> is
  // (1 + 2 * 3) / 3 up to the ramp, and sigma/P is 1 / <P>, not <1 / P>. The strain grows by 0.6
  // in 3 time units whatever the rows in between say about the rate.
  const std::vector<StageSampleRow> rows{{0, 0.0, 2.5, 1, 1}, {1, 0.4, 3.5, 1, 1}, {1, 0.4, 3.0, 1, 3}, {3, 0.6, 3.0, 1, 3}};
  const auto s = stageAverages(rows);
  ASSERT_TRUE(s.has_value());
  EXPECT_DOUBLE_EQ(s->duration, 3);
  EXPECT_NEAR(s->sigmaXYoverP, 1 / (7.0 / 3), 1e-12);
  EXPECT_NEAR(s->shearRate, 0.2, 1e-12);
  EXPECT_NEAR(s->Z, (0.5 * (2.5 + 3.5) * 1 + 3.0 * 2) / 3, 1e-12);
  EXPECT_DOUBLE_EQ(s->Zmin, 2.5);
  EXPECT_EQ(s->samples, 4);
  EXPECT_FALSE(stageAverages({rows[0]}).has_value());
}

}  // namespace
}  // namespace shearjam
