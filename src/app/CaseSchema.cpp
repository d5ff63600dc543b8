#include "shearjam/app/CaseSchema.hpp"

#include "shearjam/io/Case.hpp"

namespace shearjam::app {
namespace {

using io::ParamType;

io::ParameterDecl real(std::string section, std::string key, std::string unit, std::string def,
                       std::optional<double> min, std::optional<double> max, std::string help,
                       bool minExclusive = false) {
  io::ParameterDecl d;
  d.section = std::move(section);
  d.key = std::move(key);
  d.type = ParamType::Real;
  d.unit = std::move(unit);
  d.defaultValue = std::move(def);
  d.min = min;
  d.max = max;
  d.minExclusive = minExclusive;
  d.help = std::move(help);
  return d;
}

io::ParameterDecl integer(std::string section, std::string key, std::string def, double min, double max,
                          std::string help) {
  io::ParameterDecl d = real(std::move(section), std::move(key), "", std::move(def), min, max, std::move(help));
  d.type = ParamType::Integer;
  return d;
}

bool on(const io::Case& c, const char* effect) { return c.boolean("effects", effect); }

io::Schema build() {
  io::Schema s;
  s.addSection({"system", "The particles and the cell.", "", {}});
  s.addSection({"effects", "Which physics the scene contains; nothing else is computed or stored.", "", {}});
  s.addSection({"lubrication", "Regularised pairwise lubrication (model.md §3).", "effects.lubrication = on",
                [](const io::Case& c) { return on(c, "lubrication"); }});
  s.addSection({"contact", "Soft-constraint normal contacts (model.md §4).", "effects.contact = on",
                [](const io::Case& c) { return on(c, "contact"); }});
  s.addSection({"friction", "Tangential springs with a Coulomb cap (model.md §4).",
                "effects.friction = <mu>|inf", [](const io::Case& c) {
                  return c.offOrRealOrInfinity("effects", "friction").has_value() && on(c, "contact");
                }});
  s.addSection({"protocol", "The stress programme (model.md §7).", "", {}});
  s.addSection({"integrator", "CVODE (BDF) settings.", "", {}});
  s.addSection({"output", "What is written, and how often.", "", {}});

  s.add(integer("system", "particles", "500", 2, 1e7, "number of discs (N_small/N_large = size_ratio^2)"));
  s.add(real("system", "area_fraction", "", "0.77", 0, 0.95, "phi = sum pi a_i^2 / (L_x L_y)", true));
  s.add(real("system", "size_ratio", "a", "1.4", 1, 10, "radius of the large discs (small = 1)"));
  s.add(integer("system", "seed", "1", 0, 4294967295.0, "seed of the random initial configuration"));
  {
    io::ParameterDecl d;
    d.section = "system";
    d.key = "configuration";
    d.type = ParamType::Path;
    d.defaultValue = "";
    d.help = "start from this configuration file (shearjam generate) instead of a random packing";
    s.add(d);
  }
  s.add(real("system", "skin", "a", "0.5", 0.05, 5, "pair-list skin", true));

  for (const char* effect : {"lubrication", "contact"}) {
    io::ParameterDecl d;
    d.section = "effects";
    d.key = effect;
    d.type = ParamType::Boolean;
    d.defaultValue = "on";
    d.help = std::string("switch ") + effect + " on or off";
    s.add(d);
  }
  {
    io::ParameterDecl d;
    d.section = "effects";
    d.key = "friction";
    d.type = ParamType::OffOrRealOrInfinity;
    d.defaultValue = "inf";
    d.min = 0;
    d.minExclusive = true;
    d.help = "friction coefficient mu: off (no springs at all), a positive number, or inf (never slides)";
    s.add(d);
  }
  s.add(real("lubrication", "regularisation", "", "1e-3", 0, 1, "delta in 1/(xi + delta)", true));
  s.add(real("lubrication", "cutoff", "", "0.5", 0, 10, "reduced gap xi_c beyond which pairs do not interact", true));
  s.add(real("contact", "normal_stiffness", "F0/a", "2000", 0, 1e9,
             "k_n; 2000 keeps the largest overlap below 2% of a for phi <= 0.84 (docs/performance.md)", true));
  s.add(real("friction", "tangential_stiffness", "F0/a", "0", 0, 1e9, "k_t; 0 means 0.5 k_n"));
  s.add(real("friction", "relaxation_time", "t0", "1e-3", 0, 1, "out of contact a spring relaxes as ds/dt = -s/tau", true));
  s.add(real("friction", "engagement_overlap", "a", "2e-4", 0, 0.1,
             "mu = inf only: the spring force engages linearly over this overlap (0: a jump at contact break)"));

  {
    io::ParameterDecl d = real("protocol", "stage", "sigma0", "", -1e6, 1e6,
                               "imposed shear stress of each stage, one key per stage, in order "
                               "(none given: the reversal protocol 1, -1, 0)");
    d.repeated = true;
    d.defaultValue = "";
    s.add(d);
  }
  s.add(real("protocol", "max_strain", "", "5", 0, 1e6, "gamma_max: a stage ends unjammed at this strain", true));
  s.add(real("protocol", "max_stage_time", "t0", "1e7", 0, 1e15, "a stage also ends after this time", true));
  s.add(real("protocol", "velocity_threshold", "a gdot0", "1e-3", 0, 1, "jammed: max |V_i| below this ...", true));
  s.add(real("protocol", "rate_threshold", "gdot0", "1e-8", 0, 1, "... and |gdot| below this", true));

  s.add(real("integrator", "rtol", "", "1e-4", 1e-14, 0.1, "relative tolerance"));
  s.add(integer("integrator", "max_order", "5", 1, 5, "largest BDF order"));
  s.add(integer("integrator", "max_nonlinear_iterations", "6", 1, 50, "Newton iterations per step before a failure"));
  s.add(integer("integrator", "max_steps", "100000000", 1, 1e15,
                "integrator steps allowed in the whole run; running out is a failure (diagnostic, exit 3)"));
  s.add(real("integrator", "atol_position", "a", "0", 0, 1, "absolute tolerance of positions; 0: 1e-3 / k_n"));

  s.add(real("output", "sample_strain", "", "0.01", 0, 10, "a time-series row at least every this much strain", true));
  s.add(integer("output", "sample_steps", "20", 1, 1e9, "... or every this many steps"));
  s.add(real("output", "snapshot_strain", "", "0", 0, 1e6, "an extra snapshot every this much strain (0: none)"));
  s.add(real("output", "checkpoint_seconds", "s", "300", 0, 1e9, "write a checkpoint every this many seconds", true));
  return s;
}

}  // namespace

const io::Schema& caseSchema() {
  static const io::Schema schema = build();
  return schema;
}

const char* const kDefaultCase = R"(# Default case: the paper's stress-reversal test (Seto et al. 2019, Fig. 2)
# at phi = 0.77 with mu = infinity, sized to finish in about two minutes on a laptop core.
[system]
particles = 160
area_fraction = 0.77
seed = 1

[effects]
lubrication = on
contact = on
friction = inf

[protocol]
stage = 1
stage = -1
stage = 0
max_strain = 5
)";

}  // namespace shearjam::app
