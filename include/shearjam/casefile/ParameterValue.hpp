#pragma once
// Checking and describing parameter values as text. Shared by the parser (which reports what was
// expected), the Case getters (which convert) and the generated documentation, so the three can
// never disagree on what a type accepts.
#include <optional>
#include <string>
#include <string_view>

#include "shearjam/casefile/ParameterDecl.hpp"

namespace shearjam::io {

// "real", "integer", "boolean", ... as shown in the documentation.
std::string typeName(ParamType type);
// "> 0", ">= 1", "< 1", "in [0, 1)", or "" without bounds.
std::string describeRange(const ParameterDecl& decl);
// What a valid value looks like, for messages: "a real number > 0 (F0/a)".
std::string describeExpectation(const ParameterDecl& decl);
// The allowed values in short, for documentation tables: "> 0", "off, > 0 or inf", "a, b, c".
std::string describeAllowed(const ParameterDecl& decl);

// Whether `text` (already trimmed) is a valid value of `decl`, bounds and choices included.
bool isValidValue(const ParameterDecl& decl, std::string_view text);
bool isWithinBounds(const ParameterDecl& decl, double value);

// on|off|true|false|yes|no|1|0 in any letter case; nullopt otherwise.
std::optional<bool> parseBoolean(std::string_view text);
// "inf", "+inf", "infinity" in any letter case.
bool isInfinityWord(std::string_view text);
// "off" in any letter case.
bool isOffWord(std::string_view text);

// Whether `text` survives being written as "key = text" and read back: no '#', no newline, no ';'
// after a blank (those start comments) and no surrounding blanks (those are trimmed).
bool isRepresentableInIni(std::string_view text);

}  // namespace shearjam::io
