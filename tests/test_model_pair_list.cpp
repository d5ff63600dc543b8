// The model across a change of its pair list (numerics.md "State"): the rebuild that afterStep
// makes once the particles have used half the skin, and resizeState when the spring capacity ran
// out at a rebuild. Both change the layout of the springs but not the state's meaning: the springs
// and modes of pairs that stay listed are kept, and the right-hand side at the same physical state
// is the same before and after.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "TestScenes.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"

namespace shearjam {
namespace {

Eigen::VectorXd rates(StressControlledModel& model, const std::vector<Real>& y) {
  Eigen::VectorXd r(model.size());
  model.rhs(0, y.data(), r.data());
  return r;
}

// Random springs (|k_t s| up to 0.15, a fraction of the normal forces) on every owned slot, and
// every other owned slot sliding: the rebuild must keep values and modes alike.
void loadSprings(StressControlledModel& model, std::vector<Real>& y, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(-3e-3, 3e-3);
  std::vector<StressControlledModel::SpringRecord> records = model.springRecords(y.data());
  for (std::size_t k = 0; k < records.size(); ++k) {
    records[k].value = u(rng);
    records[k].mode = k % 2 ? SpringMode::Slide : SpringMode::Stick;
  }
  model.restoreSprings(records, y);
}

struct SlotState {
  Index slot;
  Real value;
  SpringMode mode;
};

// Slot, spring and mode of each listed pair, by pair.
std::map<PairIndex, SlotState> springsByPair(const StressControlledModel& model, const std::vector<Real>& y) {
  std::map<PairIndex, SlotState> out;
  const auto& pairs = model.pairList().pairs();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Index slot = model.springSlots().slotOf()[k];
    if (slot >= 0) out[pairs[k]] = {slot, y[model.layout().spring(slot)], model.springMode(slot)};
  }
  return out;
}

// A dense lubricated frictional suspension (mu = 0.5, sliding and sticking springs); every particle
// moves by 0.3 of the skin, so the skin used is 0.6: past afterStep's rebuild threshold of 0.5, but
// below 1, so the old list still holds every interacting pair and the rates must not change.
TEST(PairListRebuild, KeepsTheSpringsOfPersistingPairsAndTheRates) {
  Scene scene = testing::withAllEffects(testing::bidisperseScene(16, 0.82, 2), 0.5);
  scene.skin = 0.5;
  const std::vector<Vec2> x0 = testing::partiallyRelaxed(scene, testing::randomPositions(scene, 2), 0.04, 200);
  StressControlledModel model(scene);
  std::vector<Real> y = model.makeState(x0, std::vector<Real>(x0.size(), 0.0), 0.0);
  model.setImposedStress(1);
  loadSprings(model, y, 2);

  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> angle(0, 2 * M_PI);
  for (Index i = 0; i < model.layout().particles; ++i) {
    const Real a = angle(rng);
    y[model.layout().x(i)] += 0.3 * scene.skin * std::cos(a);
    y[model.layout().y(i)] += 0.3 * scene.skin * std::sin(a);
  }
  const auto pairsBefore = model.pairList().pairs();
  const auto springsBefore = springsByPair(model, y);
  const Eigen::VectorXd ratesBefore = rates(model, y);
  const long buildsBefore = model.pairListBuilds();

  model.afterStep(0, y.data());
  ASSERT_EQ(model.pairListBuilds(), buildsBefore + 1) << "no rebuild at a skin use of 0.6";
  ASSERT_FALSE(model.needsResize());
  ASSERT_NE(model.pairList().pairs(), pairsBefore) << "the rebuild changed nothing: a weak test";

  // Persisting pairs keep slot, spring and mode; the others' slots are free or new and stick.
  const auto springsAfter = springsByPair(model, y);
  int persisting = 0;
  for (const auto& [pair, after] : springsAfter) {
    const auto before = springsBefore.find(pair);
    if (before == springsBefore.end()) {
      EXPECT_EQ(after.mode, SpringMode::Stick) << "a new pair " << pair.i << "-" << pair.j << " slides";
      continue;
    }
    ++persisting;
    EXPECT_EQ(after.slot, before->second.slot);
    EXPECT_EQ(after.value, before->second.value);
    EXPECT_EQ(after.mode, before->second.mode);
  }
  EXPECT_GT(persisting, 0);
  for (Index s = 0; s < model.layout().springCapacity; ++s)
    if (model.springSlots().owner(s).i < 0) {
      EXPECT_EQ(model.springMode(s), SpringMode::Stick) << "free slot " << s;
    }

  // The same physical state gives the same rates: only the summation order over pairs changed.
  const Eigen::VectorXd ratesAfter = rates(model, y);
  EXPECT_LT((ratesAfter - ratesBefore).norm(), 1e-12 * ratesBefore.norm());
}

TEST(PairListRebuild, NoRebuildBelowHalfTheSkin) {
  Scene scene = testing::withAllEffects(testing::bidisperseScene(16, 0.82, 2), 0.5);
  const std::vector<Vec2> x0 = testing::partiallyRelaxed(scene, testing::randomPositions(scene, 2), 0.04, 200);
  StressControlledModel model(scene);
  std::vector<Real> y = model.makeState(x0, std::vector<Real>(x0.size(), 0.0), 0.0);
  y[model.layout().x(3)] += 0.2 * scene.skin;  // skin used 0.4
  const long builds = model.pairListBuilds();
  model.afterStep(0, y.data());
  EXPECT_EQ(model.pairListBuilds(), builds);
}

// Sixteen discs on a sparse 4 x 4 lattice have no listed pair: the spring capacity is its minimum,
// 16. Gathered into a tight cluster they list many more pairs than that, and the rebuild runs out.
TEST(ResizeState, GrowsTheCapacityAndKeepsStateSpringsAndModes) {
  Scene scene = testing::withUserEffects(testing::bidisperseScene(16, 0.3, 1),
                                         {"effects.lubrication=off", "effects.friction=0.5"});
  scene.skin = 0.3;
  const Real spacing = scene.lx / 4;
  std::vector<Vec2> sparse, cluster;
  for (int k = 0; k < 16; ++k) {
    sparse.push_back({(k % 4 + 0.5) * spacing, (k / 4 + 0.5) * spacing});
    cluster.push_back({0.25 * scene.lx + 2.3 * (k % 4), 0.25 * scene.ly + 2.3 * (k / 4)});
  }
  StressControlledModel model(scene);
  std::vector<Real> y = model.makeState(sparse, std::vector<Real>(16, 0.0), 0.0);
  model.setImposedStress(1);
  ASSERT_TRUE(model.pairList().pairs().empty());
  const Index capacity = model.layout().springCapacity;
  ASSERT_EQ(capacity, 16);
  for (int k = 0; k < 16; ++k) {
    y[model.layout().x(k)] = cluster[k].x;
    y[model.layout().y(k)] = cluster[k].y;
    y[model.layout().angle(k)] = 0.1 * k;
  }
  y[model.layout().strain()] = 0.02;
  model.afterStep(0, y.data());
  ASSERT_TRUE(model.needsResize());
  ASSERT_GT(static_cast<Index>(model.pairList().pairs().size()), capacity);
  loadSprings(model, y, 7);
  const auto springsBefore = springsByPair(model, y);
  ASSERT_EQ(static_cast<Index>(springsBefore.size()), capacity) << "every slot is owned";
  const Eigen::VectorXd ratesBefore = rates(model, y);

  const std::vector<Real> grown = model.resizeState(y);
  const StateLayout& L = model.layout();
  EXPECT_FALSE(model.needsResize());
  ASSERT_GT(L.springCapacity, capacity);
  ASSERT_EQ(static_cast<Index>(grown.size()), L.size());
  for (Index i = 0; i < L.particles; ++i) {
    EXPECT_EQ(grown[L.x(i)], y[L.x(i)]);
    EXPECT_EQ(grown[L.y(i)], y[L.y(i)]);
    EXPECT_EQ(grown[L.angle(i)], y[L.angle(i)]);
  }
  EXPECT_EQ(grown[L.strain()], y[y.size() - 1]);
  // The old owners keep slot, spring and mode; every listed pair has a slot now, the new ones at 0.
  const auto springsAfter = springsByPair(model, grown);
  EXPECT_EQ(springsAfter.size(), model.pairList().pairs().size());
  for (const auto& [pair, after] : springsAfter) {
    const auto before = springsBefore.find(pair);
    if (before == springsBefore.end()) {
      EXPECT_EQ(after.value, 0.0);
      EXPECT_EQ(after.mode, SpringMode::Stick);
      continue;
    }
    EXPECT_EQ(after.slot, before->second.slot);
    EXPECT_EQ(after.value, before->second.value);
    EXPECT_EQ(after.mode, before->second.mode);
  }
  // Pairs without a slot had no spring force, and their new springs start at 0: the particle and
  // strain rates and the old slots' spring rates are unchanged.
  const Eigen::VectorXd ratesAfter = rates(model, grown);
  const Index np = 3 * L.particles;
  EXPECT_LT((ratesAfter.head(np) - ratesBefore.head(np)).norm(), 1e-14 * ratesBefore.head(np).norm());
  EXPECT_EQ(ratesAfter(L.strain()), ratesBefore(ratesBefore.size() - 1));
  EXPECT_EQ(ratesAfter.segment(np, capacity), ratesBefore.segment(np, capacity));
}

}  // namespace
}  // namespace shearjam
