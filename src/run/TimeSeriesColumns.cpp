#include "shearjam/run/TimeSeriesColumns.hpp"

#include "shearjam/dynamics/Evaluation.hpp"

namespace shearjam::app {

namespace {
Real count(std::size_t n) { return static_cast<Real>(n); }
}  // namespace

// Units (model.md §2): time t0, lengths a, velocities a/t0, stresses sigma0 (the imposed |sigma'| = 1).
// The stress parts: contact (normal contacts and springs), non-contact (the optional direct forces,
// repulsion, ...; zero without one), lubrication (the velocity stresslets and the strain forcing).
const std::vector<TimeSeriesColumn>& timeSeriesColumns() {
  static const std::vector<TimeSeriesColumn> columns{
      {"time", "t0", [](const Sample& s) { return s.time; }},
      {"strain", "1", [](const Sample& s) { return s.evaluation->strain; }},
      {"shear_rate", "1/t0", [](const Sample& s) { return s.evaluation->shearRate; }},
      {"sigma_xy", "sigma0", [](const Sample& s) { return s.stress.total.xy; }},
      {"pressure", "sigma0", [](const Sample& s) { return s.stress.pressure(); }},
      {"stage", "1", [](const Sample& s) { return static_cast<Real>(s.stage); }},
      {"contacts", "1", [](const Sample& s) { return count(s.contacts.size()); }},
      {"Z_nonrattler", "1", [](const Sample& s) { return s.count.Z; }},
      {"rattlers", "1", [](const Sample& s) { return count(s.count.rattlers); }},
      {"max_overlap", "a", [](const Sample& s) { return s.maxOverlap; }},
      {"max_nonaffine_velocity", "a/t0", [](const Sample& s) { return s.evaluation->maxNonaffineVelocity; }},
      {"sigma_xx", "sigma0", [](const Sample& s) { return s.stress.total.xx; }},
      {"sigma_yy", "sigma0", [](const Sample& s) { return s.stress.total.yy; }},
      {"contact_sigma_xy", "sigma0", [](const Sample& s) { return s.stress.contact.xy; }},
      {"noncontact_sigma_xy", "sigma0", [](const Sample& s) { return s.stress.nonContact.xy; }},
      {"lubrication_sigma_xy", "sigma0", [](const Sample& s) { return s.stress.lubrication.xy; }},
      {"steps", "1", [](const Sample& s) { return static_cast<Real>(s.counters.steps); }},
      {"factorizations", "1", [](const Sample& s) { return static_cast<Real>(s.factorizations); }},
  };
  return columns;
}

std::vector<std::string> timeSeriesColumnNames() {
  std::vector<std::string> names;
  for (const TimeSeriesColumn& c : timeSeriesColumns()) names.emplace_back(c.name);
  return names;
}

}  // namespace shearjam::app
