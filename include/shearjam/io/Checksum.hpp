#pragma once
// Content checksums for the files a resume depends on: FNV-1a (64 bits) written as
// "fnv1a64:<16 hex digits>". Not for security, only to find damage: a change of any single byte
// always changes the value (each step of FNV-1a is a bijection of its state), and other changes
// go unseen with a chance of about 2^-64.
#include <cstdint>
#include <string>
#include <string_view>

namespace shearjam::io {

std::uint64_t fnv1a64(std::string_view text, std::uint64_t start = 14695981039346656037ull);
// "fnv1a64:%016x" of `text`.
std::string checksumOf(std::string_view text);

// A JSON object's text that ends with its own checksum: `objectText` (one JSON object, written
// by dumpJson on one line) gets a last member "checksum": "fnv1a64:...", computed over the whole
// text with the sixteen hex digits as zeros.
std::string withChecksumMember(std::string_view objectText);
// Empty when `text` ends with a checksum member that matches it; otherwise what is wrong (no
// checksum member at its end, or which value was found and which one the content has).
std::string checksumMemberProblem(std::string_view text);

}  // namespace shearjam::io
