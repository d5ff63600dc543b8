#pragma once
// The columns of timeseries.tsv, one table: each column's name, its unit (model.md §2) and how it is
// read from a sample. A new column is one line in TimeSeriesColumns.cpp.
#include <string>
#include <vector>

#include "shearjam/core/Types.hpp"
#include "shearjam/protocol/Sample.hpp"

namespace shearjam::app {

struct TimeSeriesColumn {
  const char* name;
  const char* unit;  // "1" for pure numbers and counts
  Real (*value)(const Sample&);
};

const std::vector<TimeSeriesColumn>& timeSeriesColumns();
// The names alone, in order: the table's header.
std::vector<std::string> timeSeriesColumnNames();

}  // namespace shearjam::app
