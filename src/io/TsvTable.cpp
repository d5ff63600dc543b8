#include "shearjam/io/TsvTable.hpp"

#include <set>
#include <stdexcept>

#include "shearjam/core/Errors.hpp"
#include "shearjam/io/NumberText.hpp"
#include "shearjam/io/TextFile.hpp"

namespace shearjam::io {

namespace {

// numpy.genfromtxt(names=True) treats '#' as a comment and mangles blanks, so such names could
// not be read back under the name they were written with.
bool isValidColumnName(const std::string& name) {
  return !name.empty() && name.find_first_of(" \t\r\n#") == std::string::npos;
}

std::vector<std::string_view> splitTabs(std::string_view line) {
  std::vector<std::string_view> fields;
  while (true) {
    const std::size_t tab = line.find('\t');
    fields.push_back(line.substr(0, tab));
    if (tab == std::string_view::npos) return fields;
    line.remove_prefix(tab + 1);
  }
}

}  // namespace

TsvTable::TsvTable(std::vector<std::string> columnNames) : names_(std::move(columnNames)) {
  if (names_.empty()) throw std::invalid_argument("TsvTable: no columns");
  std::set<std::string> seen;
  for (const std::string& name : names_) {
    if (!isValidColumnName(name)) throw std::invalid_argument("TsvTable: invalid column name \"" + name + "\"");
    if (!seen.insert(name).second) throw std::invalid_argument("TsvTable: column \"" + name + "\" given twice");
  }
}

void TsvTable::addRow(std::vector<double> values) {
  if (values.size() != names_.size())
    throw std::invalid_argument("TsvTable::addRow: " + std::to_string(values.size()) + " values for " +
                                std::to_string(names_.size()) + " columns");
  rows_.push_back(std::move(values));
}

std::string TsvTable::headerLine() const {
  std::string line;
  for (std::size_t i = 0; i < names_.size(); ++i) line += (i == 0 ? "" : "\t") + names_[i];
  return line + "\n";
}

std::string TsvTable::rowLine(const std::vector<double>& values) const {
  if (values.size() != names_.size())
    throw std::invalid_argument("TsvTable::rowLine: " + std::to_string(values.size()) + " values for " +
                                std::to_string(names_.size()) + " columns");
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) line += '\t';
    line += formatReal(values[i], 10);
  }
  return line + "\n";
}

std::string TsvTable::text() const {
  std::string out = headerLine();
  for (const auto& row : rows_) out += rowLine(row);
  return out;
}

std::optional<std::size_t> TsvData::columnIndex(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  return std::nullopt;
}

std::vector<double> TsvData::column(std::string_view name) const {
  const auto index = columnIndex(name);
  if (!index) throw InputError("TSV table: expected a column \"" + std::string(name) + "\"");
  std::vector<double> values;
  values.reserve(rows.size());
  for (const auto& row : rows) values.push_back(row[*index]);
  return values;
}

TsvData readTsv(const std::filesystem::path& path) { return parseTsv(readTextFile(path, "table"), path.string()); }

TsvData parseTsv(std::string_view text, std::string_view sourceName) {
  const auto fail = [&](std::size_t line, const std::string& message) {
    return InputError(std::string(sourceName) + ": line " + std::to_string(line) + ": " + message);
  };
  TsvData data;
  const auto lines = splitLines(text);
  bool haveHeader = false;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const std::string_view line = lines[n];
    if (line.empty()) continue;
    const auto fields = splitTabs(line);
    if (!haveHeader) {
      for (std::string_view name : fields) {
        if (name.empty()) throw fail(n + 1, "expected a header of tab-separated column names, got an empty name");
        data.names.emplace_back(name);
      }
      haveHeader = true;
      continue;
    }
    if (fields.size() != data.names.size())
      throw fail(n + 1, "expected " + std::to_string(data.names.size()) + " tab-separated numbers, got " +
                            std::to_string(fields.size()));
    std::vector<double> row;
    row.reserve(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const auto value = parseReal(fields[i]);
      if (!value)
        throw fail(n + 1, "column " + data.names[i] + ": expected a number, got \"" + std::string(fields[i]) + "\"");
      row.push_back(*value);
    }
    data.rows.push_back(std::move(row));
  }
  if (!haveHeader) throw InputError(std::string(sourceName) + ": expected a header line of column names, got an empty file");
  return data;
}

}  // namespace shearjam::io
