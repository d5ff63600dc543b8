#pragma once
// JSON through nlohmann-json. ordered_json keeps members in insertion order, so that summaries and
// checkpoints are stable and diffable; doubles are written in their shortest exact form (a
// write/read round trip is bit-exact) and non-finite numbers as null.
//
// Files read back from disk (run.json, checkpoint.json, summary.json) are bad input when they are
// not what we wrote: every failure, of the syntax or of a member's presence or type, is turned
// into a shearjam::InputError naming the file (and, for members, their JSON path).
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "shearjam/core/Errors.hpp"

namespace shearjam::io {

using Json = nlohmann::ordered_json;

// One JSON text; a syntax error names `sourceName`, the line and the column.
Json parseJson(std::string_view text, std::string_view sourceName = "JSON");
// A whole file (InputError when it is missing or unreadable, naming `what`).
Json readJsonFile(const std::filesystem::path& path, std::string_view what);

// indent < 0: one line. Invalid UTF-8 in strings is replaced (U+FFFD) rather than refused: an
// output is never lost to a stray byte of a user's text.
std::string dumpJson(const Json& value, int indent = -1);

// nlohmann's message without its "[json.exception.type_error.302] " prefix.
std::string jsonMessage(const nlohmann::json::exception& e);

// Runs `read` (which takes members out of a parsed document with at()/get<>()) and turns a missing
// member or a member of the wrong type into an InputError naming `sourceName`.
template <class F>
decltype(auto) readJsonFields(std::string_view sourceName, F&& read) {
  try {
    return read();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string(sourceName) + ": " + jsonMessage(e));
  }
}

}  // namespace shearjam::io
