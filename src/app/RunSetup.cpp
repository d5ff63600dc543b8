#include "shearjam/app/RunSetup.hpp"

#include <algorithm>

#include "shearjam/core/Errors.hpp"
#include "shearjam/geometry/RandomPacking.hpp"
#include "shearjam/io/ConfigurationFile.hpp"

namespace shearjam::app {

RunSetup setupFromCase(const io::Case& c) {
  RunSetup s;
  s.scene.skin = c.real("system", "skin");
  if (c.boolean("effects", "lubrication"))
    s.scene.lubrication = LubricationParameters{c.real("lubrication", "regularisation"), c.real("lubrication", "cutoff")};
  const auto mu = c.offOrRealOrInfinity("effects", "friction");
  if (c.boolean("effects", "contact")) {
    s.scene.contact = NormalContactParameters{c.real("contact", "normal_stiffness")};
    if (mu) {
      TangentialSpringParameters f;
      const Real kt = c.real("friction", "tangential_stiffness");
      f.stiffness = kt > 0 ? kt : 0.5 * s.scene.contact->stiffness;
      f.friction = *mu;
      f.relaxationTime = c.real("friction", "relaxation_time");
      f.engagementOverlap = c.real("friction", "engagement_overlap");
      s.scene.friction = f;
    }
  } else if (mu) {
    throw InputError(c.sourceName() + ": [effects] friction: friction needs contacts (effects.contact = on) or friction = off");
  }
  s.integrator.rtol = c.real("integrator", "rtol");
  s.integrator.maxOrder = static_cast<int>(c.integer("integrator", "max_order"));
  s.integrator.maxNonlinearIterations = static_cast<int>(c.integer("integrator", "max_nonlinear_iterations"));
  s.integrator.deltaGammaMaxSetup = c.real("integrator", "delta_gamma_setup");
  s.integrator.setupFrequency = c.integer("integrator", "setup_frequency");
  s.tolerances.position = c.real("integrator", "scale_position");
  s.tolerances.spring = c.real("integrator", "scale_spring");
  s.tolerances.imageShift = c.real("integrator", "scale_image_shift");
  s.plan.maxSteps = static_cast<long>(c.integer("integrator", "max_steps"));

  s.plan.stresses = c.reals("protocol", "stage");
  if (s.plan.stresses.empty()) s.plan.stresses = {1, -1, 0};
  s.plan.maxStageStrain = c.real("protocol", "max_strain");
  s.plan.maxStageTime = c.real("protocol", "max_stage_time");
  s.plan.velocityThreshold = c.real("protocol", "velocity_threshold");
  s.plan.rateThreshold = c.real("protocol", "rate_threshold");
  s.plan.jamConfirmationTime = c.real("protocol", "jam_confirmation_time");
  s.plan.sampleStrain = c.real("output", "sample_strain");
  s.plan.sampleSteps = static_cast<int>(c.integer("output", "sample_steps"));
  s.output.snapshotStrain = c.real("output", "snapshot_strain");
  s.output.checkpointSeconds = c.real("output", "checkpoint_seconds");
  return s;
}

InitialConfiguration makeInitialConfiguration(const io::Case& c, Scene& scene) {
  InitialConfiguration init;
  const std::string file = c.path("system", "configuration").string();
  if (!file.empty()) {
    io::ConfigurationData d;
    try {
      d = io::readConfiguration(file);
    } catch (const InputError& e) {
      throw InputError(c.sourceName() + ": [system] configuration: " + e.what());
    }
    scene.lx = d.Lx;
    scene.ly = d.Ly;
    scene.radius = d.radius;
    init.position = d.position;
    init.angle = d.angle.empty() ? std::vector<Real>(d.position.size(), 0.0) : d.angle;
    init.strain = d.strain;
    init.state = "configuration_file";
    init.minGap = smallestGap(Packing{d.Lx, d.Ly, d.radius, d.position});
    init.maxOverlap = std::max(0.0, -init.minGap);
    return init;
  }
  PackingSettings p;
  p.particles = static_cast<int>(c.integer("system", "particles"));
  p.areaFraction = c.real("system", "area_fraction");
  p.sizeRatio = c.real("system", "size_ratio");
  p.seed = static_cast<unsigned long>(c.integer("system", "seed"));
  p.minGap = c.real("system", "min_gap");
  p.relaxation = c.string("system", "relaxation") == "brownian" ? PackingRelaxation::Brownian : PackingRelaxation::Fire;
  const Packing packing = makeRandomPacking(p);
  scene.lx = packing.lx;
  scene.ly = packing.ly;
  scene.radius = packing.radius;
  init.position = packing.position;
  init.angle.assign(packing.position.size(), 0.0);
  init.maxOverlap = packing.maxOverlap;
  init.minGap = packing.minGap;
  init.state = packingStateName(packing);
  init.relaxationSteps = packing.iterations;
  return init;
}

}  // namespace shearjam::app
