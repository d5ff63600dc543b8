// A run with `effects.contact = off` (lubrication only) whose discs overlap, through the recorder:
// the overlapping pairs are recorded as geometric contacts (they count for Z and the rattlers),
// with zero normal and tangential force, and nothing reads the absent contact law. RunRecorder
// used to ask the empty std::optional for the normal force (undefined behaviour that printed 0 by
// luck); here the model lives in storage filled with NaN bytes, so that such a read shows up as a
// NaN force instead of passing unseen.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <new>

#include <unistd.h>

#include "TestScenes.hpp"
#include "shearjam/io/TsvTable.hpp"
#include "shearjam/protocol/Sample.hpp"
#include "shearjam/run/RunRecorder.hpp"

namespace shearjam {
namespace {

namespace fs = std::filesystem;

// A StressControlledModel constructed in place over bytes 0xFF (a NaN as a double): the absent
// effects' std::optional storage keeps those bytes, since an empty optional never writes its payload.
class ModelOverNaNBytes {
 public:
  explicit ModelOverNaNBytes(Scene scene) {
    std::memset(storage_, 0xFF, sizeof storage_);
    model_ = new (storage_) StressControlledModel(std::move(scene));
  }
  ~ModelOverNaNBytes() { model_->~StressControlledModel(); }
  ModelOverNaNBytes(const ModelOverNaNBytes&) = delete;
  ModelOverNaNBytes& operator=(const ModelOverNaNBytes&) = delete;
  StressControlledModel& operator*() { return *model_; }

 private:
  alignas(StressControlledModel) unsigned char storage_[sizeof(StressControlledModel)];
  StressControlledModel* model_ = nullptr;
};

TEST(RecorderWithContactsOff, OverlappingPairsAreRecordedWithoutForces) {
  Scene scene = testing::bidisperseScene(16, 0.85, 3);
  scene.lubrication = LubricationParameters{};
  ASSERT_FALSE(scene.contact);
  ASSERT_FALSE(scene.friction);
  auto owner = std::make_unique<ModelOverNaNBytes>(scene);
  StressControlledModel& model = **owner;
  const std::vector<Vec2> x = testing::partiallyRelaxed(scene, testing::randomPositions(scene, 3), 0.1, 50);
  std::vector<Real> y = model.makeState(x, std::vector<Real>(x.size(), 0.0), 0.0);
  model.setImposedStress(1);
  const Evaluation& e = model.evaluate(y.data());
  int overlapping = 0;
  for (const PairGeometry& g : e.pairs) overlapping += g.gap < 0;
  ASSERT_GT(overlapping, 0) << "the test needs overlapping pairs";

  const fs::path dir = fs::temp_directory_path() / ("shearjam_recorder_contact_off_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    // nextSnapshotStrain = 0: the first sample writes a snapshot with its contacts file.
    app::RunRecorder recorder(dir, model, 1.0, app::RecorderPosition{});
    const Sample s = makeSample(model.view(), e, 0.0, 0, 0.0);
    EXPECT_EQ(static_cast<int>(s.contacts.size()), overlapping);
    EXPECT_EQ(s.stress.contact.xy, 0.0);
    recorder.onSample(s);
    recorder.flush();
  }

  const io::TsvData contacts = io::readTsv(dir / "snapshots" / "0000_strain.contacts.tsv");
  ASSERT_EQ(static_cast<int>(contacts.rows.size()), overlapping);
  for (const char* column : {"normal_force", "tangential_force"})
    for (double f : contacts.column(column)) EXPECT_EQ(f, 0.0) << column;
  const io::TsvData series = io::readTsv(dir / "timeseries.tsv");
  ASSERT_EQ(series.rows.size(), 1u);
  EXPECT_EQ(series.column("contacts")[0], overlapping);
  EXPECT_EQ(series.column("contact_sigma_xy")[0], 0.0);
  EXPECT_TRUE(std::isfinite(series.column("sigma_xy")[0]));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shearjam
