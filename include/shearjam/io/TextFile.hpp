#pragma once
// Reading a whole input file, with the failure worded as bad input (shearjam::InputError).
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace shearjam::io {

// `what` names the kind of file for the message: "<path>: cannot read the <what>: <reason>".
std::string readTextFile(const std::filesystem::path& path, std::string_view what);

// A bad value as an error message shows it: in double quotes, at most `maxChars` characters of
// it (then "..." and its length), so that a huge value cannot flood the terminal.
std::string quotedExcerpt(std::string_view value, std::size_t maxChars = 80);

// The lines of `text` without their '\n' (and without a '\r' before it); no empty last line
// for text that ends with a newline.
std::vector<std::string_view> splitLines(std::string_view text);

}  // namespace shearjam::io
