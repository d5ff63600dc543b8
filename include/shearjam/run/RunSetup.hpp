#pragma once
// Everything a run needs, built from a validated case: the scene, the initial configuration, the
// integrator settings and the stress programme. No work is done before this succeeds.
#include <functional>
#include <string>
#include <vector>

#include "shearjam/casefile/Case.hpp"
#include "shearjam/dynamics/Scene.hpp"
#include "shearjam/dynamics/ToleranceScales.hpp"
#include "shearjam/integrate/IntegratorSettings.hpp"
#include "shearjam/protocol/StagePlan.hpp"
#include "shearjam/protocol/ZminSampler.hpp"
#include "shearjam/run/Checkpoint.hpp"
#include "shearjam/run/RunRecorder.hpp"

namespace shearjam::app {

struct InitialConfiguration {
  std::vector<Vec2> position;
  std::vector<Real> angle;
  Real strain = 0;
  Real maxOverlap = 0;  // largest overlap, in a (after the relaxation of a random packing)
  Real minGap = 0;      // the smallest surface gap (negative: an overlap)
  // "contact_free" (a relaxed random packing below jamming), "minimum_overlap" (above it) or
  // "configuration_file" (system.configuration); recorded in run.json.
  std::string state;
  long relaxationSteps = 0;  // of the random packing's relaxation (one force evaluation each)
  Real areaFraction = 0;
  Real sizeRatio = 1;
  std::string file;                   // the configuration file, empty for a random packing
  std::vector<std::string> warnings;  // to print before the run starts
};

struct OutputSettings {
  Real snapshotStrain = declaredDefault(recorderParameters(), "output", "snapshot_strain");
  long checkpointSteps = static_cast<long>(declaredDefault(checkpointParameters(), "output", "checkpoint_steps"));
  Real zminStrainInterval = declaredDefault(zminSamplerParameters(), "output", "zmin_strain_interval");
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
// The initial configuration: the case's configuration file, or a relaxed random packing, checked
// (ConfigurationCheck.hpp). With a configuration file, [system] particles, area_fraction,
// size_ratio and seed are not used: a value given for one of them that disagrees with the file is
// a warning, unless it comes from the embedded default case (`caseIsDefault`).
InitialConfiguration makeInitialConfiguration(const io::Case& c, Scene& scene, bool caseIsDefault = false);

// The smallest rtol the BDF route can honour in this box: the error test compares the centres'
// changes with rtol x scale_position, and the centres themselves are rounded to eps |x| with |x|
// up to L_x + L_y (unwrapped, sheared); below ten times that rounding the step collapses instead
// of the error falling (issue: rtol 1e-14 at N = 64 took steps of 1e-12 t0 for ever).
Real smallestHonouredRtol(Real lx, Real ly, Real positionScale);
// Refuses a case whose rtol is below smallestHonouredRtol for its box, naming the key and the
// smallest value allowed (before any integration; forward Euler does not use rtol).
void refuseUnreachableTolerance(const io::Case& c, const RunSetup& s);

// Runs `build` (which constructs a pair list) and words a "box too small" error with the keys
// that decide the box and the list distance.
void explainBoxTooSmall(const io::Case& c, const std::function<void()>& build);

// The case-file keys RunSetup reads itself: the starting configuration, and the [effects] switches
// (the optional effects' from their registry, physics/OptionalEffects.cpp).
std::vector<ParameterDecl> configurationParameters();
std::vector<ParameterDecl> effectSwitchParameters();

}  // namespace shearjam::app
