#pragma once
// Particle configurations (initial states, final states, checkpoints) as text:
//   # shearjam configuration v1
//   box <Lx> <Ly>
//   strain <gamma>
//   particles <N>
//   # id radius x y angle
//   <N lines: id radius x y angle>
// Reals are written with 17 significant digits, so a write/read round trip is exact.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "shearjam/core/Vec2.hpp"

namespace shearjam::io {

struct ConfigurationData {
  double Lx = 0, Ly = 0, strain = 0;
  std::vector<double> radius;
  std::vector<Vec2> position;
  std::vector<double> angle;  // may be left empty: written as zeros
};

// std::invalid_argument when the per-particle vectors disagree in length.
std::string formatConfiguration(const ConfigurationData& data);
// Atomic (see AtomicFile.hpp): std::runtime_error naming the path on failure.
void writeConfiguration(const std::filesystem::path& path, const ConfigurationData& data);

// Strict: a missing or wrong header, a wrong number of fields, a non-numeric or non-finite value,
// a box side or radius <= 0, ids out of order, or a particle count that differs from N is a
// shearjam::InputError naming the file, the line and what was expected.
ConfigurationData readConfiguration(const std::filesystem::path& path);
ConfigurationData parseConfiguration(std::string_view text, std::string_view sourceName);

}  // namespace shearjam::io
