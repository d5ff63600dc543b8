#include "shearjam/casefile/SchemaDocs.hpp"

#include <sstream>

#include "shearjam/casefile/ParameterValue.hpp"

namespace shearjam::io {

namespace {

std::string defaultText(const ParameterDecl& p) {
  if (!p.defaultValue) return "required";
  if (p.repeated && p.defaultValue->empty()) return "none";
  return *p.defaultValue;
}

std::string typeText(const ParameterDecl& p) { return typeName(p.type) + (p.repeated ? ", repeated" : ""); }

// A table cell: '|' would end the cell and a line break the row.
std::string cell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string code(const std::string& text) { return "`" + text + "`"; }

std::string formerNamesText(const ParameterDecl& p) {
  std::string names;
  for (const std::string& n : p.formerNames) names += (names.empty() ? "" : ", ") + n;
  return "formerly " + names + ", still read";
}

}  // namespace

std::string schemaText(const Schema& schema) {
  std::ostringstream out;
  out << "Case file keys: [section] headers, \"key = value\" lines, comments start with # or ;\n"
         "Override any key with --set section.key=value.\n";
  for (const SectionDecl& section : schema.sections()) {
    out << "\n[" << section.name << "]";
    if (!section.help.empty()) out << "  " << section.help;
    out << "\n";
    if (!section.enabledBy.empty()) out << "  (allowed only with " << section.enabledBy << ")\n";
    for (const ParameterDecl* p : schema.parametersOf(section.name)) {
      out << "  " << p->key << "\n";
      out << "      type:    " << typeText(*p) << "\n";
      if (!p->unit.empty()) out << "      unit:    " << p->unit << "\n";
      out << "      default: " << defaultText(*p) << "\n";
      out << "      allowed: " << describeAllowed(*p) << "\n";
      if (!p->help.empty()) out << "      " << p->help << "\n";
      if (!p->formerNames.empty()) out << "      " << formerNamesText(*p) << "\n";
    }
  }
  return out.str();
}

std::string schemaMarkdown(const Schema& schema) {
  std::ostringstream out;
  out << "# Case file reference\n\n"
         "<!-- Generated from the parameter declarations (`shearjam case --schema`); do not edit. -->\n\n"
         "A case file is INI text: `[section]` headers followed by `key = value` lines. Comments start "
         "with `#` anywhere or with `;` at the start of a line or after a blank. Keys marked *repeated* "
         "may be given several times; their order is kept. Any key can be overridden on the command line "
         "with `--set section.key=value`, which is checked in the same way.\n";
  for (const SectionDecl& section : schema.sections()) {
    out << "\n## [" << section.name << "]\n\n";
    if (!section.help.empty()) out << section.help << "\n\n";
    if (!section.enabledBy.empty()) out << "Allowed only with `" << section.enabledBy << "`.\n\n";
    const auto parameters = schema.parametersOf(section.name);
    if (parameters.empty()) {
      out << "No keys.\n";
      continue;
    }
    out << "| Key | Type | Unit | Default | Allowed | Description |\n"
           "|---|---|---|---|---|---|\n";
    for (const ParameterDecl* p : parameters) {
      const std::string defaultCell = !p->defaultValue                            ? "*required*"
                                      : p->repeated && p->defaultValue->empty() ? "none"
                                      : p->defaultValue->empty()                ? "(empty)"
                                                                                : cell(code(*p->defaultValue));
      out << "| " << cell(code(p->key)) << " | " << cell(typeText(*p)) << " | " << cell(p->unit) << " | "
          << defaultCell << " | " << cell(describeAllowed(*p)) << " | "
          << cell(p->formerNames.empty() ? p->help : p->help + " (" + formerNamesText(*p) + ")") << " |\n";
    }
  }
  return out.str();
}

}  // namespace shearjam::io
