#pragma once
// Reading a whole input file, with the failure worded as bad input (shearjam::InputError).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace shearjam::io {

// `what` names the kind of file for the message: "<path>: cannot read the <what>: <reason>".
std::string readTextFile(const std::filesystem::path& path, std::string_view what);

// The lines of `text` without their '\n' (and without a '\r' before it); no empty last line
// for text that ends with a newline.
std::vector<std::string_view> splitLines(std::string_view text);

}  // namespace shearjam::io
