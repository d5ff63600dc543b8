#include "shearjam/casefile/Schema.hpp"

#include <cctype>
#include <stdexcept>

#include "shearjam/casefile/ParameterValue.hpp"

namespace shearjam::io {

namespace {

bool isNameCharacter(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
}

// Keys may not contain '.', which separates section and key in "section.key" (--set and
// Boost.Program_options names); sections may, as in [lubrication.cutoff].
bool isValidKeyName(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!isNameCharacter(c)) return false;
  return true;
}

bool isValidSectionName(std::string_view name) {
  if (name.empty() || name.front() == '.' || name.back() == '.') return false;
  for (char c : name)
    if (!isNameCharacter(c) && c != '.') return false;
  return true;
}

std::string qualifiedName(std::string_view section, std::string_view key) {
  return std::string(section) + "." + std::string(key);
}

bool isNumericType(ParamType type) {
  return type == ParamType::Real || type == ParamType::Integer || type == ParamType::RealOrInfinity ||
         type == ParamType::OffOrRealOrInfinity;
}

void checkDeclaration(const ParameterDecl& p) {
  const std::string label = "[" + p.section + "] " + p.key;
  const auto fail = [&](const std::string& why) { throw std::logic_error("Schema: " + label + ": " + why); };
  if (!isValidKeyName(p.key)) fail("invalid key name (letters, digits, '_' and '-' only)");
  if ((p.type == ParamType::Choice) != !p.choices.empty())
    fail("choices are required for, and only for, a Choice parameter");
  if ((p.min || p.max) && !isNumericType(p.type)) fail("bounds given for a non-numeric type");
  if (p.min && p.max && *p.min > *p.max) fail("min > max");
  if (!p.defaultValue) return;
  if (p.repeated && p.defaultValue->empty()) return;  // "no values"
  if (!isValidValue(p, *p.defaultValue))
    fail("default \"" + *p.defaultValue + "\" is not " + describeExpectation(p));
  if (!isRepresentableInIni(*p.defaultValue)) fail("default cannot be written in a case file");
}

}  // namespace

void Schema::addSection(SectionDecl section) {
  if (!isValidSectionName(section.name))
    throw std::logic_error("Schema: invalid section name \"" + section.name + "\"");
  if (sectionIndex_.count(section.name) != 0)
    throw std::logic_error("Schema: section [" + section.name + "] declared twice");
  sectionIndex_.emplace(section.name, sections_.size());
  sections_.push_back(std::move(section));
}

void Schema::add(ParameterDecl parameter) {
  if (sectionIndex_.count(parameter.section) == 0)
    throw std::logic_error("Schema: [" + parameter.section + "] " + parameter.key +
                           ": the section must be declared before its parameters");
  checkDeclaration(parameter);
  std::string name = qualifiedName(parameter.section, parameter.key);
  if (parameterIndex_.count(name) != 0 || formerIndex_.count(name) != 0)
    throw std::logic_error("Schema: [" + parameter.section + "] " + parameter.key +
                           " declared twice (or as another key's former name)");
  for (const std::string& former : parameter.formerNames) {
    const std::size_t dot = former.rfind('.');
    if (dot == std::string::npos || !isValidSectionName(former.substr(0, dot)) || !isValidKeyName(former.substr(dot + 1)))
      throw std::logic_error("Schema: [" + parameter.section + "] " + parameter.key + ": former name \"" + former +
                             "\" is not section.key");
    if (parameterIndex_.count(former) != 0 || formerIndex_.count(former) != 0 || former == name)
      throw std::logic_error("Schema: [" + parameter.section + "] " + parameter.key + ": former name " + former +
                             " is already taken");
    formerIndex_.emplace(former, parameters_.size());
  }
  parameterIndex_.emplace(std::move(name), parameters_.size());
  parameters_.push_back(std::move(parameter));
}

std::optional<std::size_t> Schema::sectionIndex(std::string_view name) const {
  const auto it = sectionIndex_.find(name);
  if (it == sectionIndex_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> Schema::parameterIndex(std::string_view section, std::string_view key) const {
  // Without the '.' check "a.b" + "c" and "a" + "b.c" would be the same name.
  if (key.find('.') != std::string_view::npos) return std::nullopt;
  const auto it = parameterIndex_.find(qualifiedName(section, key));
  if (it == parameterIndex_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> Schema::formerParameterIndex(std::string_view section, std::string_view key) const {
  if (key.find('.') != std::string_view::npos) return std::nullopt;
  const auto it = formerIndex_.find(qualifiedName(section, key));
  if (it == formerIndex_.end()) return std::nullopt;
  return it->second;
}

const SectionDecl* Schema::findSection(std::string_view name) const {
  const auto index = sectionIndex(name);
  return index ? &sections_[*index] : nullptr;
}

const ParameterDecl* Schema::find(std::string_view section, std::string_view key) const {
  const auto index = parameterIndex(section, key);
  return index ? &parameters_[*index] : nullptr;
}

std::vector<const ParameterDecl*> Schema::parametersOf(std::string_view section) const {
  std::vector<const ParameterDecl*> result;
  for (const ParameterDecl& p : parameters_)
    if (p.section == section) result.push_back(&p);
  return result;
}

}  // namespace shearjam::io
