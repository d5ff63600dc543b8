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

// The longest line a case or configuration file may have. Longer is not such a file (a binary
// file, /dev/zero), and reading it whole would hold all of it in memory.
constexpr std::size_t kMaxInputLineBytes = std::size_t{1} << 20;
// readTextFile that stops at the first line longer than `maxLineBytes` with an InputError naming
// the file and the line, having read no more than that line.
std::string readTextFileWithLineLimit(const std::filesystem::path& path, std::string_view what,
                                      std::size_t maxLineBytes = kMaxInputLineBytes);

// A bad value as an error message shows it: in double quotes, at most `maxChars` characters of
// it (then "..." and its length), so that a huge value cannot flood the terminal.
std::string quotedExcerpt(std::string_view value, std::size_t maxChars = 80);

// The lines of `text` without their '\n' (and without a '\r' before it); no empty last line
// for text that ends with a newline.
std::vector<std::string_view> splitLines(std::string_view text);

}  // namespace shearjam::io
