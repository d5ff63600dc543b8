#include "shearjam/io/TextFile.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "shearjam/core/Errors.hpp"

namespace shearjam::io {

namespace {

InputError readFailure(const std::filesystem::path& path, std::string_view what, const std::string& why) {
  return InputError(path.string() + ": cannot read the " + std::string(what) + ": " + why);
}

// The file opened for reading, or an InputError that names it and says why not.
std::ifstream openForReading(const std::filesystem::path& path, std::string_view what) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw readFailure(path, what, "no such file");
  // An ifstream opens a directory without complaint and then reads nothing.
  if (std::filesystem::is_directory(path, error)) throw readFailure(path, what, "it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw readFailure(path, what, errno != 0 ? std::strerror(errno) : "cannot open it");
  return in;
}

}  // namespace

std::string readTextFile(const std::filesystem::path& path, std::string_view what) {
  std::ifstream in = openForReading(path, what);
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw readFailure(path, what, "read error");
  return content.str();
}

std::string readTextFileWithLineLimit(const std::filesystem::path& path, std::string_view what,
                                      std::size_t maxLineBytes) {
  std::ifstream in = openForReading(path, what);
  std::string content;
  std::vector<char> chunk(1 << 16);
  std::size_t lineStart = 0, line = 1;
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const std::size_t got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    const std::size_t from = content.size();
    content.append(chunk.data(), got);
    for (std::size_t k = from; k < content.size(); ++k)
      if (content[k] == '\n') {
        lineStart = k + 1;
        ++line;
      }
    if (content.size() - lineStart > maxLineBytes)
      throw InputError(path.string() + ": line " + std::to_string(line) + " is longer than " +
                       std::to_string(maxLineBytes) + " bytes: not a " + std::string(what) +
                       " (a binary file, or one without line breaks?)");
  }
  if (in.bad()) throw readFailure(path, what, "read error");
  return content;
}

std::string quotedExcerpt(std::string_view value, std::size_t maxChars) {
  std::string out(1, '"');
  if (value.size() <= maxChars) {
    out.append(value);
    out += '"';
    return out;
  }
  out.append(value.substr(0, maxChars));
  out += "...\" (" + std::to_string(value.size()) + " characters)";
  return out;
}

std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
  }
  return lines;
}

}  // namespace shearjam::io
