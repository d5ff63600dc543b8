#include "shearjam/casefile/Case.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "shearjam/casefile/ParameterValue.hpp"
#include "shearjam/io/NumberText.hpp"

namespace shearjam::io {

namespace {

std::string label(std::string_view section, std::string_view key) {
  return "[" + std::string(section) + "] " + std::string(key);
}

std::vector<std::string> defaultValues(const ParameterDecl& decl) {
  if (decl.repeated && decl.defaultValue->empty()) return {};
  return {*decl.defaultValue};
}

// The values were validated when assigned, so a failed conversion here is a bug.
double toReal(std::string_view text) {
  if (isInfinityWord(text)) return std::numeric_limits<double>::infinity();
  const auto value = parseReal(text);
  if (!value) throw std::logic_error("Case: stored value \"" + std::string(text) + "\" is not a number");
  return *value;
}

std::string singleLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

}  // namespace

Case::Case(Schema schema, std::string sourceName)
    : schema_(std::make_shared<const Schema>(std::move(schema))), sourceName_(std::move(sourceName)) {
  const auto& parameters = schema_->parameters();
  entries_.resize(parameters.size());
  for (std::size_t i = 0; i < parameters.size(); ++i)
    if (parameters[i].defaultValue) entries_[i] = {defaultValues(parameters[i]), ValueSource::Default, true};
  sectionEnabled_.assign(schema_->sections().size(), true);
}

std::size_t Case::indexOf(std::string_view section, std::string_view key, const char* getter) const {
  const auto index = schema_->parameterIndex(section, key);
  if (!index) throw std::logic_error(std::string("Case::") + getter + ": " + label(section, key) + " is not declared");
  return *index;
}

void Case::assign(std::string_view section, std::string_view key, std::vector<std::string> values,
                  ValueSource source) {
  const std::size_t index = indexOf(section, key, "assign");
  const ParameterDecl& decl = schema_->parameters()[index];
  if (!decl.repeated && values.size() != 1)
    throw std::logic_error("Case::assign: " + label(section, key) + " takes exactly one value");
  for (const std::string& value : values)
    if (!isValidValue(decl, value))
      throw std::logic_error("Case::assign: " + label(section, key) + ": \"" + value + "\" is not " +
                             describeExpectation(decl));
  entries_[index] = {std::move(values), source, true};
}

void Case::setSectionEnabled(std::string_view section, bool enabled) {
  const auto index = schema_->sectionIndex(section);
  if (!index) throw std::logic_error("Case::setSectionEnabled: [" + std::string(section) + "] is not declared");
  sectionEnabled_[*index] = enabled;
}

const Case::Entry& Case::valueEntry(std::string_view section, std::string_view key, const char* getter,
                                    std::initializer_list<ParamType> accepted, bool repeatedWanted) const {
  const std::size_t index = indexOf(section, key, getter);
  const ParameterDecl& decl = schema_->parameters()[index];
  if (std::find(accepted.begin(), accepted.end(), decl.type) == accepted.end())
    throw std::logic_error(std::string("Case::") + getter + ": " + label(section, key) + " is declared as " +
                           typeName(decl.type));
  if (decl.repeated != repeatedWanted)
    throw std::logic_error(std::string("Case::") + getter + ": " + label(section, key) +
                           (decl.repeated ? " is repeated: use reals() or strings()" : " is not repeated"));
  const Entry& entry = entries_[index];
  if (!entry.hasValue)
    throw std::logic_error(std::string("Case::") + getter + ": " + label(section, key) +
                           " has no value (its section is disabled and it has no default)");
  return entry;
}

double Case::real(std::string_view section, std::string_view key) const {
  return toReal(valueEntry(section, key, "real", {ParamType::Real, ParamType::Integer}, false).values.front());
}

long long Case::integer(std::string_view section, std::string_view key) const {
  const std::string& text = valueEntry(section, key, "integer", {ParamType::Integer}, false).values.front();
  const auto value = parseInteger(text);
  if (!value) throw std::logic_error("Case: stored value \"" + text + "\" is not an integer");
  return *value;
}

bool Case::boolean(std::string_view section, std::string_view key) const {
  const std::string& text = valueEntry(section, key, "boolean", {ParamType::Boolean}, false).values.front();
  const auto value = parseBoolean(text);
  if (!value) throw std::logic_error("Case: stored value \"" + text + "\" is not a boolean");
  return *value;
}

const std::string& Case::string(std::string_view section, std::string_view key) const {
  return valueEntry(section, key, "string",
                    {ParamType::Real, ParamType::Integer, ParamType::Boolean, ParamType::String,
                     ParamType::RealOrInfinity, ParamType::OffOrRealOrInfinity, ParamType::Choice,
                     ParamType::Path},
                    false)
      .values.front();
}

std::filesystem::path Case::path(std::string_view section, std::string_view key) const {
  return valueEntry(section, key, "path", {ParamType::Path, ParamType::String}, false).values.front();
}

double Case::realOrInfinity(std::string_view section, std::string_view key) const {
  return toReal(valueEntry(section, key, "realOrInfinity",
                           {ParamType::Real, ParamType::Integer, ParamType::RealOrInfinity}, false)
                    .values.front());
}

std::optional<double> Case::offOrRealOrInfinity(std::string_view section, std::string_view key) const {
  const std::string& text = valueEntry(section, key, "offOrRealOrInfinity",
                                       {ParamType::Real, ParamType::Integer, ParamType::RealOrInfinity,
                                        ParamType::OffOrRealOrInfinity},
                                       false)
                                .values.front();
  if (isOffWord(text)) return std::nullopt;
  return toReal(text);
}

std::vector<double> Case::reals(std::string_view section, std::string_view key) const {
  const Entry& entry =
      valueEntry(section, key, "reals", {ParamType::Real, ParamType::Integer, ParamType::RealOrInfinity}, true);
  std::vector<double> values;
  values.reserve(entry.values.size());
  for (const std::string& text : entry.values) values.push_back(toReal(text));
  return values;
}

const std::vector<std::string>& Case::strings(std::string_view section, std::string_view key) const {
  const std::size_t index = indexOf(section, key, "strings");
  const Entry& entry = entries_[index];
  if (!entry.hasValue)
    throw std::logic_error("Case::strings: " + label(section, key) +
                           " has no value (its section is disabled and it has no default)");
  return entry.values;
}

bool Case::isSet(std::string_view section, std::string_view key) const {
  const Entry& entry = entries_[indexOf(section, key, "isSet")];
  return entry.hasValue && entry.source != ValueSource::Default;
}

ValueSource Case::source(std::string_view section, std::string_view key) const {
  return entries_[indexOf(section, key, "source")].source;
}

bool Case::hasValue(std::string_view section, std::string_view key) const {
  return entries_[indexOf(section, key, "hasValue")].hasValue;
}

bool Case::sectionEnabled(std::string_view section) const {
  const auto index = schema_->sectionIndex(section);
  if (!index) throw std::logic_error("Case::sectionEnabled: [" + std::string(section) + "] is not declared");
  return sectionEnabled_[*index];
}

std::string Case::toIni() const {
  std::ostringstream out;
  out << "# shearjam case, fully resolved: every key of every enabled section, defaults included\n";
  if (!sourceName_.empty()) out << "# read from " << singleLine(sourceName_) << "\n";
  const auto& sections = schema_->sections();
  for (std::size_t s = 0; s < sections.size(); ++s) {
    if (!sectionEnabled_[s]) continue;
    std::string body;
    for (const ParameterDecl* decl : schema_->parametersOf(sections[s].name)) {
      const Entry& entry = entries_[*schema_->parameterIndex(decl->section, decl->key)];
      if (!entry.hasValue) continue;
      // The note is a comment, so it is dropped again when the text is read back.
      const char* note = entry.source == ValueSource::Default       ? "  # default"
                         : entry.source == ValueSource::CommandLine ? "  # --set"
                                                                    : "";
      for (const std::string& value : entry.values) body += decl->key + " = " + value + note + "\n";
    }
    if (!body.empty()) out << "\n[" << sections[s].name << "]\n" << body;
  }
  return out.str();
}

bool Case::sameValues(const Case& other) const {
  const auto& parameters = schema_->parameters();
  if (parameters.size() != other.schema_->parameters().size()) return false;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const auto j = other.schema_->parameterIndex(parameters[i].section, parameters[i].key);
    if (!j) return false;
    const Entry& mine = entries_[i];
    const Entry& theirs = other.entries_[*j];
    if (mine.hasValue != theirs.hasValue || mine.values != theirs.values) return false;
  }
  const auto& sections = schema_->sections();
  if (sections.size() != other.schema_->sections().size()) return false;
  for (std::size_t s = 0; s < sections.size(); ++s) {
    const auto t = other.schema_->sectionIndex(sections[s].name);
    if (!t || sectionEnabled_[s] != other.sectionEnabled_[*t]) return false;
  }
  return true;
}

}  // namespace shearjam::io
