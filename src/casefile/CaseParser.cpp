#include "shearjam/casefile/CaseParser.hpp"

#include <boost/program_options/errors.hpp>
#include <boost/program_options/options_description.hpp>
#include <boost/program_options/parsers.hpp>
#include <boost/program_options/value_semantic.hpp>
#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "IniPreprocessor.hpp"
#include "shearjam/casefile/EditDistance.hpp"
#include "shearjam/casefile/ParameterValue.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/io/TextFile.hpp"

namespace shearjam::io {

namespace {

namespace po = boost::program_options;
using detail::trimBlanks;

constexpr const char* kCommandLine = "--set";

// One "key = value" from the file or one --set override.
struct Assignment {
  std::string section, key, value;
  bool fromCommandLine = false;
  int line = 0;  // in the file; 0 for --set
};

// At most 80 characters of a bad value (quotedExcerpt).
std::string inQuotes(std::string_view text) { return quotedExcerpt(text); }
std::string label(std::string_view section, std::string_view key) {
  return "[" + std::string(section) + "] " + std::string(key);
}
std::string lineNote(int line) { return line > 0 ? " (line " + std::to_string(line) + ")" : ""; }

// Every problem found, so the user can fix them all in one go; thrown as one InputError with
// the file's problems first, in line order, then those of --set.
class ProblemList {
 public:
  explicit ProblemList(std::string sourceName) : sourceName_(std::move(sourceName)) {}
  // `line` 0: about the file as a whole (a missing key), listed after the problems of lines.
  void inFile(const std::string& message, int line = 0, bool appendLine = true) {
    problems_.push_back({false, line > 0 ? line : std::numeric_limits<int>::max(),
                         sourceName_ + ": " + message + (appendLine ? lineNote(line) : "")});
  }
  void about(const Assignment& a, const std::string& message) {
    if (!a.fromCommandLine) return inFile(message, a.line);
    problems_.push_back({true, 0, std::string(kCommandLine) + ": " + message});
  }
  void throwIfAny() {
    if (problems_.empty()) return;
    std::stable_sort(problems_.begin(), problems_.end(), [](const Problem& a, const Problem& b) {
      return std::pair(a.commandLine, a.line) < std::pair(b.commandLine, b.line);
    });
    std::string message;
    for (const Problem& p : problems_) message += (message.empty() ? "" : "\n") + p.message;
    throw InputError(message);
  }

 private:
  struct Problem {
    bool commandLine;
    int line;
    std::string message;
  };
  std::string sourceName_;
  std::vector<Problem> problems_;
};

std::string sectionSuggestion(const Schema& schema, std::string_view section) {
  std::vector<std::string> names;
  for (const SectionDecl& s : schema.sections()) names.push_back(s.name);
  if (const auto match = closestMatch(section, names)) return " (did you mean [" + *match + "]?)";
  std::string known;
  for (const std::string& name : names) known += (known.empty() ? "[" : ", [") + name + "]";
  return " (known sections: " + known + ")";
}

std::string keySuggestion(const Schema& schema, std::string_view section, std::string_view key) {
  std::vector<std::string> keys;
  for (const ParameterDecl* p : schema.parametersOf(section)) keys.push_back(p->key);
  if (const auto match = closestMatch(key, keys)) return " (did you mean '" + *match + "'?)";
  // A key written under the wrong header is a common slip.
  for (const ParameterDecl& p : schema.parameters())
    if (p.key == key) return " (did you mean " + label(p.section, p.key) + "?)";
  std::string known;
  for (const std::string& k : keys) known += (known.empty() ? "" : ", ") + k;
  return " (keys of [" + std::string(section) + "]: " + (known.empty() ? "none" : known) + ")";
}

std::string choiceSuggestion(const ParameterDecl& decl, std::string_view value) {
  if (decl.type != ParamType::Choice) return "";
  if (const auto match = closestMatch(value, decl.choices)) return " (did you mean \"" + *match + "\"?)";
  return "";
}

std::vector<Assignment> fileAssignments(const detail::PreprocessedIni& ini, const Schema& schema,
                                        ProblemList& problems) {
  po::options_description declared;
  for (const ParameterDecl& p : schema.parameters())
    declared.add_options()((p.section + "." + p.key).c_str(), po::value<std::string>());
  std::istringstream in(ini.text);
  po::parsed_options parsed(&declared);
  try {
    // Unknown keys are let through so that they can be reported with suggestions below.
    parsed = po::parse_config_file(in, declared, /*allow_unregistered=*/true);
  } catch (const po::error& e) {
    // The preprocessor hands over well-formed lines only, so this is not expected; still a user
    // file caused it.
    problems.inFile(e.what());
    return {};
  }
  if (parsed.options.size() != ini.keys.size())
    throw std::logic_error("parseCase: Boost.Program_options and the preprocessor disagree on the key count");
  std::vector<Assignment> result;
  for (std::size_t i = 0; i < parsed.options.size(); ++i) {
    const po::option& option = parsed.options[i];
    const detail::IniKeyLine& where = ini.keys[i];
    if (option.string_key != where.section + "." + where.key)
      throw std::logic_error("parseCase: Boost.Program_options read \"" + option.string_key +
                             "\" where the preprocessor saw " + label(where.section, where.key));
    result.push_back({where.section, where.key, option.value.empty() ? "" : option.value.front(), false,
                      where.line});
  }
  return result;
}

std::vector<Assignment> commandLineAssignments(const std::vector<std::string>& overrides, ProblemList& problems) {
  std::vector<Assignment> result;
  for (const std::string& text : overrides) {
    Assignment a;
    a.fromCommandLine = true;
    const std::size_t equals = text.find('=');
    const std::string_view name = trimBlanks(std::string_view(text).substr(0, equals));
    const std::size_t dot = name.rfind('.');
    if (equals == std::string::npos || dot == std::string_view::npos || dot == 0 || dot + 1 == name.size()) {
      problems.about(a, inQuotes(text) + ": expected section.key=value (e.g. contact.normal_stiffness=1e4), got " +
                            (equals == std::string::npos ? "no '='" : "no section.key before '='"));
      continue;
    }
    a.section = name.substr(0, dot);
    a.key = name.substr(dot + 1);
    a.value = trimBlanks(std::string_view(text).substr(equals + 1));
    // What a file could not hold, toIni() could not record either.
    if (!isRepresentableInIni(a.value)) {
      problems.about(a, label(a.section, a.key) + ": expected a value without '#', ';' after a blank or a "
                                                  "line break (they start comments in a case file), got " +
                            inQuotes(a.value));
      continue;
    }
    result.push_back(std::move(a));
  }
  return result;
}

// The values a key ends up with, and where they came from.
struct Resolved {
  std::vector<std::string> values;
  ValueSource source = ValueSource::File;
  const Assignment* first = nullptr;  // for messages
};

std::string lineList(const std::vector<const Assignment*>& given) {
  std::string lines;
  for (std::size_t i = 0; i < given.size(); ++i) {
    if (i > 0) lines += i + 1 == given.size() ? " and " : ", ";
    lines += std::to_string(given[i]->line);
  }
  return lines;
}

std::map<std::size_t, Resolved> resolveAssignments(const std::vector<Assignment>& assignments,
                                                   const std::set<std::string>& unknownFileSections,
                                                   const Schema& schema, ProblemList& problems) {
  std::map<std::size_t, std::vector<const Assignment*>> fromFile, fromCommandLine;
  for (const Assignment& a : assignments) {
    // A key's former name is read as the key (ParameterDecl::formerNames).
    const auto former = schema.formerParameterIndex(a.section, a.key);
    if (!former && !schema.findSection(a.section)) {
      // An unknown section in the file was reported once, at its header.
      if (a.fromCommandLine || unknownFileSections.count(a.section) == 0)
        problems.about(a, "[" + a.section + "]: unknown section" + sectionSuggestion(schema, a.section));
      continue;
    }
    const auto index = former ? former : schema.parameterIndex(a.section, a.key);
    if (!index) {
      problems.about(a, label(a.section, a.key) + ": unknown key" + keySuggestion(schema, a.section, a.key));
      continue;
    }
    const ParameterDecl& decl = schema.parameters()[*index];
    if (!isValidValue(decl, a.value)) {
      problems.about(a, label(a.section, a.key) + ": expected " + describeExpectation(decl) + ", got " +
                            inQuotes(a.value) + choiceSuggestion(decl, a.value));
      continue;
    }
    (a.fromCommandLine ? fromCommandLine : fromFile)[*index].push_back(&a);
  }

  std::map<std::size_t, Resolved> resolved;
  for (const auto* source : {&fromFile, &fromCommandLine}) {
    for (const auto& [index, given] : *source) {
      const ParameterDecl& decl = schema.parameters()[index];
      const bool commandLine = source == &fromCommandLine;
      if (!decl.repeated && given.size() > 1) {
        const std::string times = given.size() == 2 ? "twice" : std::to_string(given.size()) + " times";
        if (commandLine)
          problems.about(*given[1], label(decl.section, decl.key) + ": given " + times +
                                        " with --set; expected a single value");
        else
          problems.inFile(label(decl.section, decl.key) + ": given " + times + " (lines " + lineList(given) +
                              "); expected a single value",
                          given[1]->line, /*appendLine=*/false);
        continue;
      }
      // --set runs second, so its values replace the file's (for a repeated key: the whole list).
      Resolved& r = resolved[index];
      r.values.clear();
      for (const Assignment* a : given) r.values.push_back(a->value);
      r.source = commandLine ? ValueSource::CommandLine : ValueSource::File;
      r.first = given.front();
    }
  }
  return resolved;
}

void reportMissingRequired(const Case& resolvedCase, const Schema& schema, bool predicatedSections,
                           ProblemList& problems) {
  for (const ParameterDecl& p : schema.parameters()) {
    const SectionDecl& section = *schema.findSection(p.section);
    if (static_cast<bool>(section.enabled) != predicatedSections) continue;
    if (!resolvedCase.sectionEnabled(p.section) || resolvedCase.hasValue(p.section, p.key)) continue;
    problems.inFile(label(p.section, p.key) + ": missing required key; expected " + describeExpectation(p));
  }
}

}  // namespace

Case parseCaseText(const std::string& text, const std::string& sourceName, const Schema& schema,
                   const std::vector<std::string>& overrides) {
  ProblemList problems(sourceName);
  const detail::PreprocessedIni ini = detail::preprocessIni(text);
  for (const detail::IniSyntaxError& error : ini.errors) problems.inFile(error.message, error.line);

  std::set<std::string> unknownSections;
  for (const detail::IniSectionHeader& header : ini.headers) {
    if (schema.findSection(header.name) || !unknownSections.insert(header.name).second) continue;
    problems.inFile("[" + header.name + "]: unknown section" + sectionSuggestion(schema, header.name), header.line);
  }

  std::vector<Assignment> assignments = fileAssignments(ini, schema, problems);
  for (Assignment& a : commandLineAssignments(overrides, problems)) assignments.push_back(std::move(a));
  const std::map<std::size_t, Resolved> resolved = resolveAssignments(assignments, unknownSections, schema, problems);
  problems.throwIfAny();

  Case result(schema, sourceName);
  for (const auto& [index, r] : resolved) {
    const ParameterDecl& decl = schema.parameters()[index];
    result.assign(decl.section, decl.key, r.values, r.source);
  }

  // Predicates read keys of always-enabled sections, so those must be complete before they run.
  reportMissingRequired(result, schema, /*predicatedSections=*/false, problems);
  problems.throwIfAny();

  for (const SectionDecl& section : schema.sections())
    if (section.enabled) result.setSectionEnabled(section.name, section.enabled(result));

  for (const auto& [index, r] : resolved) {
    const ParameterDecl& decl = schema.parameters()[index];
    if (result.sectionEnabled(decl.section)) continue;
    const SectionDecl& section = *schema.findSection(decl.section);
    const std::string how = section.enabledBy.empty() ? "it is disabled by the other settings"
                                                      : "enable it with " + section.enabledBy;
    problems.about(*r.first, "[" + decl.section + "] given but the effect is off (" + how + "); found " +
                                 label(decl.section, decl.key));
  }
  reportMissingRequired(result, schema, /*predicatedSections=*/true, problems);
  problems.throwIfAny();
  return result;
}

Case parseCaseFile(const std::string& path, const Schema& schema, const std::vector<std::string>& overrides) {
  return parseCaseText(readTextFileWithLineLimit(path, "case file"), path, schema, overrides);
}

}  // namespace shearjam::io
