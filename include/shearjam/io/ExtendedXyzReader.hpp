#pragma once
// Reading one per-particle column back from an extended XYZ frame that formatXyz wrote (analyse
// recomputes stressed particles from the snapshots' "pressure" column).
#include <filesystem>
#include <string_view>
#include <vector>

namespace shearjam::io {

// The values of column `name` (particle-major, every component), read from the first frame of the
// file. shearjam::InputError naming the file (and the line) for a missing column or a bad row.
std::vector<double> readXyzColumn(const std::filesystem::path& path, std::string_view name);

}  // namespace shearjam::io
