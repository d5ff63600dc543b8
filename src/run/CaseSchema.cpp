#include "shearjam/run/CaseSchema.hpp"

#include <stdexcept>
#include <string_view>

#include "shearjam/casefile/Case.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/geometry/RandomPacking.hpp"
#include "shearjam/integrate/IntegratorSettings.hpp"
#include "shearjam/physics/Lubrication.hpp"
#include "shearjam/physics/NormalContact.hpp"
#include "shearjam/physics/OptionalEffect.hpp"
#include "shearjam/physics/TangentialSpring.hpp"
#include "shearjam/protocol/StagePlan.hpp"
#include "shearjam/protocol/ZminSampler.hpp"
#include "shearjam/run/Checkpoint.hpp"
#include "shearjam/run/RunRecorder.hpp"
#include "shearjam/run/RunSetup.hpp"
#include "shearjam/run/StallWatch.hpp"

namespace shearjam::app {
namespace {

bool on(const io::Case& c, std::string_view effect) { return c.boolean("effects", effect); }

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
  for (const OptionalEffect& e : optionalEffects())
    s.addSection({e.name, e.sectionHelp, "effects." + e.name + " = on",
                  [name = e.name](const io::Case& c) { return on(c, name); }});
  s.addSection({"protocol", "The stress programme (model.md §7).", "", {}});
  s.addSection({"integrator", "Time integration: CVODE (BDF, the default) or explicit Euler.", "", {}});
  s.addSection({"output", "What is written, and how often.", "", {}});

  for (const auto& d : packingParameters()) s.add(d);
  for (const auto& d : configurationParameters()) s.add(d);
  for (const auto& d : pairListParameters()) s.add(d);

  for (const auto& d : effectSwitchParameters()) s.add(d);
  // Every other key is declared by the component that owns it.
  for (const auto& list : {lubricationParameters(), normalContactParameters(), tangentialSpringParameters()})
    for (const auto& d : list) s.add(d);
  for (const OptionalEffect& e : optionalEffects())
    for (const ParameterDecl& d : e.parameters) {
      // RunSetup reads an optional effect's keys as reals from its own section.
      if (d.section != e.name || d.type != ParamType::Real || !d.defaultValue)
        throw std::logic_error("optional effect " + e.name + ": [" + d.section + "] " + d.key +
                               " must be a real key of its own section with a default");
      s.add(d);
    }
  for (const auto& list : {stagePlanParameters(), integrate::integratorParameters(), toleranceParameters(),
                           recorderParameters(), zminSamplerParameters(), checkpointParameters(), stallParameters()})
    for (const auto& d : list) s.add(d);
  return s;
}

}  // namespace

const io::Schema& caseSchema() {
  static const io::Schema schema = build();
  return schema;
}

const char* const kDefaultCase = R"(# Default case: the paper's stress-reversal test (Seto et al. 2019, Fig. 2)
# at phi = 0.77 with mu = infinity, N = 128, sized to finish in about a minute on one core.
[system]
particles = 128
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
