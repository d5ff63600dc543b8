#pragma once
// The set of declared sections and parameters, in declaration order. Owners add their own
// declarations; a duplicate or inconsistent declaration is a programming error (std::logic_error),
// found when the schema is built rather than when a user's case happens to use the key.
#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shearjam/casefile/ParameterDecl.hpp"

namespace shearjam::io {

class Schema {
 public:
  // Section names: letters, digits, '_', '-' and inner '.'. Throws std::logic_error on a duplicate.
  void addSection(SectionDecl section);
  // The section must have been added first. Key names: letters, digits, '_', '-'. Throws
  // std::logic_error on a duplicate, an invalid default, an empty choice list, min > max, ...
  void add(ParameterDecl parameter);

  // nullptr when not declared. Pointers stay valid while the schema lives (deque storage).
  const SectionDecl* findSection(std::string_view name) const;
  const ParameterDecl* find(std::string_view section, std::string_view key) const;

  // Positions in sections() / parameters(); nullopt when not declared.
  std::optional<std::size_t> sectionIndex(std::string_view name) const;
  std::optional<std::size_t> parameterIndex(std::string_view section, std::string_view key) const;
  // The parameter that section.key was a former name of (ParameterDecl::formerNames), or nullopt.
  std::optional<std::size_t> formerParameterIndex(std::string_view section, std::string_view key) const;

  const std::deque<SectionDecl>& sections() const { return sections_; }
  const std::deque<ParameterDecl>& parameters() const { return parameters_; }
  // The parameters of one section, in declaration order.
  std::vector<const ParameterDecl*> parametersOf(std::string_view section) const;

 private:
  std::deque<SectionDecl> sections_;
  std::deque<ParameterDecl> parameters_;
  std::map<std::string, std::size_t, std::less<>> sectionIndex_;
  std::map<std::string, std::size_t, std::less<>> parameterIndex_;  // "section.key"
  std::map<std::string, std::size_t, std::less<>> formerIndex_;     // former "section.key" -> parameter
};

}  // namespace shearjam::io
