#pragma once
// Everything a run needs, built from a validated case: the scene, the initial configuration, the
// integrator settings and the stress programme. No work is done before this succeeds.
#include <string>
#include <vector>

#include "shearjam/dynamics/Scene.hpp"
#include "shearjam/dynamics/ToleranceScales.hpp"
#include "shearjam/integrate/IntegratorSettings.hpp"
#include "shearjam/io/Case.hpp"
#include "shearjam/protocol/StagePlan.hpp"

namespace shearjam::app {

struct InitialConfiguration {
  std::vector<Vec2> position;
  std::vector<Real> angle;
  Real strain = 0;
  Real maxOverlap = 0;  // after the relaxation
  Real minGap = 0;      // the smallest surface gap (negative: an overlap)
  // "contact_free" (a relaxed random packing below jamming), "minimum_overlap" (above it) or
  // "configuration_file" (system.configuration); recorded in run.json.
  std::string state;
  long relaxationSteps = 0;  // of the random packing's relaxation (one force evaluation each)
};

struct OutputSettings {
  Real snapshotStrain = 0;
  Real checkpointSeconds = 300;
};

struct RunSetup {
  Scene scene;
  InitialConfiguration initial;
  integrate::IntegratorSettings integrator;
  ToleranceScales tolerances;
  StagePlan plan;
  OutputSettings output;
};

// The scene and the settings (cheap; no configuration yet).
RunSetup setupFromCase(const io::Case& c);
// The initial configuration: the case's configuration file, or a relaxed random packing.
InitialConfiguration makeInitialConfiguration(const io::Case& c, Scene& scene);

}  // namespace shearjam::app
