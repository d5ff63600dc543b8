#pragma once
// Locale-independent conversion between numbers and text, shared by every reader and writer of
// the io layer so that what one writes another reads back bit for bit (std::to_chars and
// std::from_chars never consult the C locale, unlike printf and strtod).
#include <optional>
#include <string>
#include <string_view>

namespace shearjam::io {

// Like printf("%.<significantDigits>g"); 17 digits round-trip every double exactly.
// Non-finite values come out as "nan", "inf", "-inf".
std::string formatReal(double value, int significantDigits);
// The shortest text that reads back as exactly `value` (for messages and documentation).
std::string formatReal(double value);

// The whole of `text` as a double: an optional sign, decimal or exponent notation, and also
// "nan"/"inf" (callers decide whether non-finite values are acceptable). nullopt for anything
// else, including surrounding blanks and values beyond the range of double.
std::optional<double> parseReal(std::string_view text);
// The whole of `text` as a decimal integer with an optional sign; nullopt otherwise.
std::optional<long long> parseInteger(std::string_view text);

}  // namespace shearjam::io
