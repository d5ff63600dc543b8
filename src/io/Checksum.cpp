#include "shearjam/io/Checksum.hpp"

#include <cstdio>

namespace shearjam::io {
namespace {

constexpr std::string_view kMemberStart = ",\"checksum\":\"fnv1a64:";
constexpr std::string_view kZeros = "0000000000000000";
constexpr std::string_view kEnd = "\"}";

std::string hex(std::uint64_t h) {
  char text[24];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace

std::uint64_t fnv1a64(std::string_view text, std::uint64_t h) {
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string checksumOf(std::string_view text) { return "fnv1a64:" + hex(fnv1a64(text)); }

std::string withChecksumMember(std::string_view objectText) {
  // "{...}" -> "{...,"checksum":"fnv1a64:0000000000000000"}", then the zeros replaced.
  std::string text(objectText.substr(0, objectText.size() - 1));
  text.append(kMemberStart).append(kZeros).append(kEnd);
  const std::string value = hex(fnv1a64(text));
  text.replace(text.size() - kEnd.size() - kZeros.size(), kZeros.size(), value);
  return text;
}

std::string checksumMemberProblem(std::string_view text) {
  const std::size_t tail = kMemberStart.size() + kZeros.size() + kEnd.size();
  if (text.size() < tail || text.substr(text.size() - kEnd.size()) != kEnd ||
      text.substr(text.size() - tail, kMemberStart.size()) != kMemberStart)
    return "no \"checksum\" member at its end (not written whole by this shearjam, or edited)";
  const std::size_t at = text.size() - kEnd.size() - kZeros.size();
  const std::string recorded(text.substr(at, kZeros.size()));
  std::string zeroed(text);
  zeroed.replace(at, kZeros.size(), kZeros);
  const std::string actual = hex(fnv1a64(zeroed));
  if (recorded == actual) return "";
  return "its checksum fnv1a64:" + recorded.substr(0, 16) + " does not match its content (fnv1a64:" + actual +
         "): the file was changed after it was written";
}

}  // namespace shearjam::io
