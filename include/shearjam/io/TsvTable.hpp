#pragma once
// Time series as tab-separated text: one header line of column names (no '#', so
// numpy.genfromtxt(names=True) and pandas.read_csv(sep="\t") read it as is), then one row of
// numbers per line printed with 10 significant digits.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shearjam::io {

class TsvTable {
 public:
  // Names must be non-empty, distinct, without blanks or '#' (std::invalid_argument otherwise).
  explicit TsvTable(std::vector<std::string> columnNames);

  // std::invalid_argument unless there is one value per column.
  void addRow(std::vector<double> values);

  const std::vector<std::string>& columnNames() const { return names_; }
  std::size_t rowCount() const { return rows_.size(); }

  std::string headerLine() const;                               // with its '\n'
  std::string rowLine(const std::vector<double>& values) const;  // with its '\n'; count checked
  std::string text() const;                                      // header and all rows

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> rows_;
};

struct TsvData {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;

  std::optional<std::size_t> columnIndex(std::string_view name) const;
  // One column's values; shearjam::InputError when there is no such column.
  std::vector<double> column(std::string_view name) const;
};

// Strict reading of what TsvTable writes: every row has one number per header name (blank lines
// are skipped). Errors are shearjam::InputError naming the file and the line.
TsvData readTsv(const std::filesystem::path& path);
TsvData parseTsv(std::string_view text, std::string_view sourceName);

}  // namespace shearjam::io
