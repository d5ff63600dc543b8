#pragma once
// "Did you mean ...?" suggestions for misspelt names.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shearjam::io {

// Optimal-string-alignment distance (insertions, deletions, substitutions and swaps of two
// neighbouring letters each cost 1), ignoring letter case.
std::size_t editDistance(std::string_view a, std::string_view b);

// The first candidate at the smallest distance <= maxDistance, provided that distance is also
// smaller than the candidate's length (otherwise any two-letter word would "match" any other).
std::optional<std::string> closestMatch(std::string_view word, const std::vector<std::string>& candidates,
                                        std::size_t maxDistance = 2);

}  // namespace shearjam::io
