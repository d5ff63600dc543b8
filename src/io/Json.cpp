#include "shearjam/io/Json.hpp"

#include "shearjam/io/TextFile.hpp"

namespace shearjam::io {

std::string jsonMessage(const nlohmann::json::exception& e) {
  const std::string text = e.what();
  const std::size_t end = text.find("] ");
  return text.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? text.substr(end + 2) : text;
}

Json parseJson(std::string_view text, std::string_view sourceName) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    // A syntax error (parse_error: "... at line L, column C: syntax error ...") or a number beyond
    // the range of double (out_of_range 406: "number overflow parsing '1e999'").
    throw InputError(std::string(sourceName) + ": not valid JSON: " + jsonMessage(e));
  }
}

Json readJsonFile(const std::filesystem::path& path, std::string_view what) {
  return parseJson(readTextFile(path, what), path.string());
}

std::string dumpJson(const Json& value, int indent) {
  return value.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace shearjam::io
