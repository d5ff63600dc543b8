#pragma once
// Runs the built-in default case with `key=value` overrides through the same path a user's run
// takes (schema defaults, case parsing, RunSetup), with optional observers. N = 64 unless overridden.
#include <algorithm>
#include <string>
#include <vector>

#include "shearjam/casefile/CaseParser.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"
#include "shearjam/run/CaseSchema.hpp"
#include "shearjam/run/RunSetup.hpp"

namespace shearjam::testing {

struct UserCaseRun {
  app::RunSetup setup;
  std::unique_ptr<StressControlledModel> model;

  explicit UserCaseRun(std::vector<std::string> overrides) {
    const bool sized = std::any_of(overrides.begin(), overrides.end(),
                                   [](const std::string& o) { return o.rfind("system.particles=", 0) == 0; });
    if (!sized) overrides.insert(overrides.begin(), "system.particles=64");
    const io::Case c = io::parseCaseText(app::kDefaultCase, "test case", app::caseSchema(), overrides);
    setup = app::setupFromCase(c);
    setup.initial = app::makeInitialConfiguration(c, setup.scene);
    model = std::make_unique<StressControlledModel>(setup.scene);
    model->toleranceScales() = setup.tolerances;
  }

  ProtocolResult run(const std::vector<ProtocolObserver*>& observers = {}) {
    ShearProtocol protocol(*model, setup.integrator, setup.plan);
    for (ProtocolObserver* o : observers) protocol.addObserver(*o);
    return protocol.run(model->makeState(setup.initial.position, setup.initial.angle, setup.initial.strain));
  }
};

}  // namespace shearjam::testing
