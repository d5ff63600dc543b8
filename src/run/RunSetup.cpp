#include "shearjam/run/RunSetup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "shearjam/run/ConfigurationCheck.hpp"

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
  for (const OptionalEffect& effect : optionalEffects())
    if (c.boolean("effects", effect.name)) {
      EffectValues values;
      for (const ParameterDecl& d : effect.parameters) values.set(d.key, c.real(d.section, d.key));
      s.scene.optional.push_back({&effect, std::move(values)});
    }
  s.integrator.method = integrate::methodNamed(c.string("integrator", "method"));
  s.integrator.maxDisplacement = c.real("integrator", "max_displacement");
  if (s.integrator.method == integrate::Method::ExplicitEuler) {
    // Forward Euler's stability limit falls as 1 / k_n: the default bound follows the stiffness
    // (0.01 t0 at k_n = 150, where it was measured; docs/numerics.md, "Explicit Euler").
    const Real h = c.real("integrator", "explicit_max_step");
    s.integrator.maxStep = h > 0 ? h : s.scene.contact ? 1.5 / s.scene.contact->stiffness : 0.01;
  }
  s.integrator.rtol = c.real("integrator", "rtol");
  s.integrator.maxOrder = static_cast<int>(c.integer("integrator", "max_order"));
  s.integrator.newtonMatrix = integrate::newtonMatrixNamed(c.string("integrator", "newton_matrix"));
  s.integrator.maxNonlinearIterations = static_cast<int>(c.integer("integrator", "max_nonlinear_iterations"));
  s.integrator.newtonConvergence = c.real("integrator", "newton_convergence");
  s.integrator.newtonMaxRate = c.real("integrator", "newton_max_rate");
  s.integrator.deltaGammaMaxSetup = c.real("integrator", "delta_gamma_setup");
  s.integrator.setupFrequency = c.integer("integrator", "setup_frequency");
  s.integrator.stepRatioAfterNewtonFailure = c.real("integrator", "step_ratio_after_newton_failure");
  s.integrator.modeEvents = integrate::modeEventsNamed(c.string("integrator", "contact_events"), s.integrator.rtol);
  s.integrator.eventStepRatio = c.real("integrator", "event_step_ratio");
  s.tolerances.position = c.real("integrator", "scale_position");
  s.tolerances.spring = c.real("integrator", "scale_spring");
  s.tolerances.imageShift = c.real("integrator", "scale_image_shift");
  s.plan.maxSteps = static_cast<long>(c.integer("protocol", "max_steps"));

  // No stage keys: StagePlan's own programme (a repeated key declares no list default).
  if (const std::vector<Real> stages = c.reals("protocol", "stage"); !stages.empty()) s.plan.stresses = stages;
  s.plan.maxStageStrain = c.real("protocol", "max_strain");
  s.plan.maxStageTime = c.real("protocol", "max_stage_time");
  s.plan.velocityThreshold = c.real("protocol", "velocity_threshold");
  s.plan.rateThreshold = c.real("protocol", "rate_threshold");
  s.plan.jamConfirmationTime = c.real("protocol", "jam_confirmation_time");
  s.plan.sampleStrain = c.real("output", "sample_strain");
  s.plan.sampleSteps = static_cast<int>(c.integer("output", "sample_steps"));
  s.output.snapshotStrain = c.real("output", "snapshot_strain");
  s.output.checkpointSteps = static_cast<long>(c.integer("output", "checkpoint_steps"));
  s.output.zminStrainInterval = c.real("output", "zmin_strain_interval");
  return s;
}

namespace {

// Where a value came from, for messages: the case file (or "default case"), or --set.
std::string origin(const io::Case& c, const char* section, const char* key) {
  return c.source(section, key) == io::ValueSource::CommandLine ? std::string("--set") : c.sourceName();
}

// Keys of [system] that a configuration file decides, and whether a given value disagrees with it.
void warnAboutOverriddenKeys(const io::Case& c, bool caseIsDefault, const std::string& file,
                             InitialConfiguration& init, std::size_t particles) {
  const auto given = [&](const char* key) {
    if (!c.isSet("system", key)) return false;
    return c.source("system", key) == io::ValueSource::CommandLine || !caseIsDefault;
  };
  const auto warn = [&](const char* key, const std::string& used) {
    return origin(c, "system", key) + ": [system] " + key + " = " + c.string("system", key) + " is not used: the configuration file " +
           file + " has " + used;
  };
  std::vector<std::string>& warnings = init.warnings;
  if (given("particles") && c.integer("system", "particles") != static_cast<long long>(particles))
    warnings.push_back(warn("particles", std::to_string(particles) + " particles"));
  const auto differs = [](double a, double b) { return std::abs(a - b) > 1e-6 * std::abs(b); };
  if (given("area_fraction") && differs(c.real("system", "area_fraction"), init.areaFraction))
    warnings.push_back(warn("area_fraction", "area fraction " + std::to_string(init.areaFraction)));
  if (given("size_ratio") && differs(c.real("system", "size_ratio"), init.sizeRatio))
    warnings.push_back(warn("size_ratio", "size ratio " + std::to_string(init.sizeRatio)));
}

}  // namespace

void explainBoxTooSmall(const io::Case& c, const std::function<void()>& build) {
  try {
    build();
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.find("box too small") == std::string::npos) throw;
    throw InputError(c.sourceName() + ": [system] particles / size_ratio / skin: " + what +
                     "; the box grows with [system] particles (and shrinks with area_fraction), the list distance "
                     "with [system] size_ratio, [system] skin and [lubrication] cutoff: use more particles or a "
                     "smaller skin");
  }
}

InitialConfiguration makeInitialConfiguration(const io::Case& c, Scene& scene, bool caseIsDefault) {
  InitialConfiguration init;
  const std::string file = c.path("system", "configuration").string();
  if (!file.empty()) {
    io::ConfigurationData d;
    try {
      d = io::readConfiguration(file);
    } catch (const InputError& e) {
      throw InputError(origin(c, "system", "configuration") + ": [system] configuration: " + e.what());
    }
    if (d.radius.empty())
      throw InputError(origin(c, "system", "configuration") + ": [system] configuration: " + file +
                       ": expected at least one particle");
    const auto describe = [&](int i) {
      return "particle " + std::to_string(i) + " (" + file + " line " + std::to_string(configurationLine(i)) + ")";
    };
    ConfigurationFacts facts;
    try {
      facts = checkConfiguration(d.position, d.radius, d.Lx, d.Ly, d.strain, describe);
    } catch (const InputError& e) {
      throw InputError(origin(c, "system", "configuration") + ": [system] configuration: " + e.what());
    }
    scene.lx = d.Lx;
    scene.ly = d.Ly;
    scene.radius = d.radius;
    init.position = d.position;
    init.angle = d.angle.empty() ? std::vector<Real>(d.position.size(), 0.0) : d.angle;
    init.strain = d.strain;
    init.state = "configuration_file";
    init.minGap = smallestGap(Packing{d.Lx, d.Ly, d.radius, d.position});
    init.maxOverlap = facts.maxOverlap;
    init.areaFraction = facts.areaFraction;
    init.sizeRatio = facts.sizeRatio;
    init.file = file;
    init.warnings = facts.warnings;
    warnAboutOverriddenKeys(c, caseIsDefault, file, init, d.radius.size());
    return init;
  }
  PackingSettings p;
  p.particles = static_cast<int>(c.integer("system", "particles"));
  p.areaFraction = c.real("system", "area_fraction");
  p.sizeRatio = c.real("system", "size_ratio");
  p.seed = static_cast<unsigned long>(c.integer("system", "seed"));
  p.minGap = c.real("system", "min_gap");
  p.relaxation = relaxationNamed(c.string("system", "relaxation"));
  Packing packing;
  explainBoxTooSmall(c, [&] { packing = makeRandomPacking(p); });
  scene.lx = packing.lx;
  scene.ly = packing.ly;
  scene.radius = packing.radius;
  init.position = packing.position;
  init.angle.assign(packing.position.size(), 0.0);
  init.minGap = packing.minGap;
  init.state = packingStateName(packing);
  init.relaxationSteps = packing.iterations;
  ConfigurationFacts facts;
  try {
    facts = checkConfiguration(packing.position, packing.radius, packing.lx, packing.ly, 0,
                               [](int i) { return "particle " + std::to_string(i); });
  } catch (const InputError& e) {
    throw InputError(origin(c, "system", "area_fraction") + ": [system] area_fraction = " + c.string("system", "area_fraction") +
                     ": the random packing could not be relaxed: " + e.what());
  }
  init.maxOverlap = facts.maxOverlap;
  init.areaFraction = facts.areaFraction;
  init.sizeRatio = facts.sizeRatio;
  for (const std::string& w : facts.warnings)
    init.warnings.push_back(origin(c, "system", "area_fraction") + ": [system] area_fraction = " + c.string("system", "area_fraction") +
                            ": the relaxed random packing still has large overlaps: " + w);
  return init;
}

Real smallestHonouredRtol(Real lx, Real ly, Real positionScale) {
  const Real rounding = std::numeric_limits<Real>::epsilon() * (lx + ly);
  // One significant digit, rounded up: the value a user can type back.
  const Real floor = 10 * rounding / positionScale;
  const Real decade = std::pow(10.0, std::floor(std::log10(floor)));
  return std::ceil(floor / decade) * decade;
}

void refuseUnreachableTolerance(const io::Case& c, const RunSetup& s) {
  if (s.integrator.method != integrate::Method::Bdf) return;
  const Real smallest = smallestHonouredRtol(s.scene.lx, s.scene.ly, s.tolerances.position);
  if (s.integrator.rtol >= smallest) return;
  char text[400];
  std::snprintf(text, sizeof text,
                ": [integrator] rtol = %s is below what double precision can honour in this box (%.4g x %.4g a): "
                "the centres are rounded to about %.2g a, against a tolerance of rtol x scale_position = %.2g a; "
                "the smallest rtol allowed here is %.0e",
                c.string("integrator", "rtol").c_str(), s.scene.lx, s.scene.ly,
                std::numeric_limits<Real>::epsilon() * (s.scene.lx + s.scene.ly), s.integrator.rtol * s.tolerances.position,
                smallest);
  throw InputError(origin(c, "integrator", "rtol") + text);
}

std::vector<ParameterDecl> configurationParameters() {
  ParameterDecl d;
  d.section = "system";
  d.key = "configuration";
  d.type = ParamType::Path;
  d.defaultValue = "";
  d.help = "start from this configuration file (shearjam generate) instead of a random packing";
  return {d};
}

std::vector<ParameterDecl> effectSwitchParameters() {
  std::vector<ParameterDecl> out;
  const auto addSwitch = [&out](const std::string& key, const char* defaultValue, const std::string& what) {
    out.push_back({.section = "effects", .key = key, .type = ParamType::Boolean, .defaultValue = defaultValue,
                   .help = "switch " + what + " on or off"});
  };
  addSwitch("lubrication", "on", "lubrication");
  addSwitch("contact", "on", "contact");
  for (const OptionalEffect& e : optionalEffects()) addSwitch(e.name, "off", e.what);
  ParameterDecl friction;  // a switch that also takes a value
  friction.section = "effects";
  friction.key = "friction";
  friction.type = ParamType::OffOrRealOrInfinity;
  friction.defaultValue = "inf";
  friction.min = 0;
  friction.minExclusive = true;
  friction.help = "friction coefficient mu: off (no springs at all), a positive number, or inf (never slides)";
  out.push_back(friction);
  return out;
}

}  // namespace shearjam::app
