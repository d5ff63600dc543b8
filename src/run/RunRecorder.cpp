#include "shearjam/run/RunRecorder.hpp"

#include <cmath>
#include <cstdio>

#include "shearjam/analysis/StressedNetwork.hpp"
#include "shearjam/io/AtomicFile.hpp"
#include "shearjam/io/Checksum.hpp"
#include "shearjam/io/ExtendedXyz.hpp"
#include "shearjam/protocol/StageOutcome.hpp"
#include "shearjam/run/TimeSeriesColumns.hpp"

namespace shearjam::app {

RunRecorder::RunRecorder(std::filesystem::path dir, const StressControlledModel& model, Real snapshotStrain,
                         RecorderPosition from)
    : dir_(std::move(dir)),
      model_(model),
      snapshotStrain_(snapshotStrain),
      nextSnapshotStrain_(from.nextSnapshotStrain),
      snapshots_(from.snapshots),
      snapshotFiles_(std::move(from.snapshotFiles)),
      table_(timeSeriesColumnNames()) {
  std::filesystem::create_directories(dir_ / "snapshots");
}

void RunRecorder::onSample(const Sample& s) {
  const Evaluation& e = *s.evaluation;
  std::vector<Real> row;
  row.reserve(timeSeriesColumns().size());
  for (const TimeSeriesColumn& c : timeSeriesColumns()) row.push_back(c.value(s));
  table_.addRow(row);
  if (snapshotStrain_ > 0 && std::abs(e.strain) >= nextSnapshotStrain_) {
    writeSnapshot(s, "strain");
    nextSnapshotStrain_ += snapshotStrain_;
  }
}

void RunRecorder::onStageEnd(const Sample& s, const StageResult& r) {
  // NNNN_stage<k>_jammed, _at_rest (zero stress, motion stopped) or _end (limits).
  const StageOutcome o = stageOutcome(r);
  const char* label = o == StageOutcome::Jammed ? "_jammed" : o == StageOutcome::AtRest ? "_at_rest" : "_end";
  writeSnapshot(s, std::string("stage") + std::to_string(s.stage) + label);
  flush();
}

RecorderPosition RunRecorder::position() const {
  return {table_.rowCount(), snapshots_, nextSnapshotStrain_, io::checksumOf(table_.text()), snapshotFiles_};
}

void RunRecorder::writeSnapshotFile(const std::string& name, const std::string& text) {
  io::writeFileAtomically(dir_ / name, text);
  snapshotFiles_.push_back({name, text.size(), io::checksumOf(text)});
}

void RunRecorder::flush() const { io::writeFileAtomically(dir_ / "timeseries.tsv", table_.text()); }

void RunRecorder::writeSnapshot(const Sample& s, const std::string& label) {
  const Evaluation& e = *s.evaluation;
  const std::size_t n = e.position.size();
  std::vector<Real> pressure(n);
  for (std::size_t i = 0; i < n; ++i) pressure[i] = s.stress.particlePressure(i);
  const StressedNetwork net = findStressedNetwork(pressure, s.contacts, s.contactNormals);
  std::vector<int> contactCount(n, 0);
  for (const PairIndex& c : s.contacts) {
    ++contactCount[c.i];
    ++contactCount[c.j];
  }
  io::XyzFrame f;
  f.Lx = model_.box().lx();
  f.Ly = model_.box().ly();
  f.strain = e.strain;
  f.time = s.time;
  f.extraHeader = {"Stage=" + std::to_string(s.stage)};
  for (std::size_t i = 0; i < n; ++i) f.position.push_back(model_.box().wrap(e.position[i], e.strain));
  io::XyzColumn radius{"radius", io::XyzColumn::Type::Real, 1, {}}, velocity{"velocity", io::XyzColumn::Type::Real, 2, {}},
      stress{"stress", io::XyzColumn::Type::Real, 3, {}}, ppressure{"pressure", io::XyzColumn::Type::Real, 1, {}},
      contacts{"contacts", io::XyzColumn::Type::Integer, 1, {}}, rattler{"rattler", io::XyzColumn::Type::Integer, 1, {}},
      stressed{"stressed", io::XyzColumn::Type::Integer, 1, {}};
  for (std::size_t i = 0; i < n; ++i) {
    radius.values.push_back(model_.scene().radius[i]);
    // Full velocity in the primary cell: non-affine part plus the affine flow at the wrapped y.
    velocity.values.push_back(e.velocity(3 * i) + e.shearRate * f.position[i].y);
    velocity.values.push_back(e.velocity(3 * i + 1));
    const SymTensor2& S = s.stress.perParticle[i];
    stress.values.insert(stress.values.end(), {S.xx, S.xy, S.yy});
    ppressure.values.push_back(pressure[i]);
    contacts.values.push_back(contactCount[i]);
    rattler.values.push_back(s.count.rattler[i] ? 1 : 0);
    stressed.values.push_back(net.stressed[i] ? 1 : 0);
  }
  f.columns = {radius, velocity, stress, ppressure, contacts, rattler, stressed};
  char name[64];
  std::snprintf(name, sizeof name, "%04d_%s", snapshots_++, label.c_str());
  writeSnapshotFile("snapshots/" + std::string(name) + ".xyz", io::formatXyz(f));

  // Contacts (force network): pair, normal, normal and tangential force, rattler flag.
  std::string text = "i\tj\tnx\tny\tnormal_force\ttangential_force\tremoved\n";
  std::size_t c = 0;
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const PairGeometry& g = e.pairs[k];
    if (!NormalContact::inContact(g)) continue;
    // The contact's force on i, as the evaluation summed it (normal contact and spring), along n
    // and t. With effects.contact = off an overlapping pair is a contact of the geometry (it counts
    // for Z and the rattlers) that carries no force.
    const PairDirectForce& direct = e.direct.pair[k];
    Real fn = 0, ft = 0;  // ft along t, on i
    if (direct.actedOnBy(StressSource::Contact)) {
      const PairVector& f = direct.bySource[static_cast<int>(StressSource::Contact)];
      fn = -(f(0) * g.n.x + f(1) * g.n.y);
      ft = f(0) * g.t.x + f(1) * g.t.y;
    }
    char line[256];
    std::snprintf(line, sizeof line, "%d\t%d\t%.10g\t%.10g\t%.10g\t%.10g\t%d\n", g.i, g.j, g.n.x, g.n.y, fn, ft,
                  s.count.contactRemoved[c] ? 1 : 0);
    text += line;
    ++c;
  }
  writeSnapshotFile("snapshots/" + std::string(name) + ".contacts.tsv", text);
}

std::vector<ParameterDecl> recorderParameters() {
  return {realParameter("output", "snapshot_strain", "", "0", 0, 1e6, "an extra snapshot every this much strain (0: none)")};
}

}  // namespace shearjam::app
