#pragma once
// An optional direct effect as a case file switches it on (architecture.md, "Effects as terms"):
// its [effects] switch, the keys of its own section, and its term built from their values. Each is
// listed once, in optionalEffects() (physics/OptionalEffects.cpp). The case schema (its switch and
// section), the run setup (reading the keys) and the model's list of terms (building the term) all
// read that list, so a new stateless pair force is its own file in physics/ plus one line there.
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shearjam/core/ParameterDecl.hpp"
#include "shearjam/physics/PairTerm.hpp"

namespace shearjam {

// The values of an optional effect's keys, by key (all of them real: the effect's section).
class EffectValues {
 public:
  void set(std::string key, Real value) { values_.emplace_back(std::move(key), value); }
  Real operator()(std::string_view key) const {
    for (const auto& [k, v] : values_)
      if (k == key) return v;
    throw std::logic_error("optional effect: no value for key " + std::string(key));
  }

 private:
  std::vector<std::pair<std::string, Real>> values_;
};

struct OptionalEffect {
  std::string name;         // the [effects] switch (off by default) and the name of its section
  std::string what;         // what the switch turns on, for its help text
  std::string sectionHelp;  // the section's line in docs/case-file.md
  std::vector<ParameterDecl> parameters;  // the keys of section `name`, each real with a default
  // The effect's term; its stresslet is reported as StressSource::NonContact.
  std::function<std::unique_ptr<const DirectPairTerm>(const EffectValues&)> makeTerm;
};

// Every optional direct effect, in the order their forces are summed after the contacts'.
const std::vector<OptionalEffect>& optionalEffects();

// A switched-on optional effect in a Scene, with the values its section gave.
struct OptionalEffectSetting {
  const OptionalEffect* effect = nullptr;
  EffectValues values;
};

}  // namespace shearjam
