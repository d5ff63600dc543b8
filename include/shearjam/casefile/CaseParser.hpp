#pragma once
// Reading case files (INI, via Boost.Program_options) into a validated Case.
//
// Everything is checked before these return, so a caller does no work on a bad case: unknown
// sections and keys (with "did you mean" suggestions), values of the wrong type, NaN and
// infinities where not allowed, out-of-range values, missing required keys, non-repeated keys
// given twice, sections given while disabled, malformed --set overrides and unreadable files.
// All such problems are shearjam::InputError; the message has one line per problem, of the form
//   cases/x.ini: [contact] kn: expected a real number > 0 (F0/a), got "-3" (line 12)
// Comments start with '#' anywhere or with ';' at the start of a line or after a blank.
#include <string>
#include <vector>

#include "shearjam/casefile/Case.hpp"
#include "shearjam/casefile/Schema.hpp"

namespace shearjam::io {

// `overrides` are "section.key=value" strings from --set, applied over the file and validated in
// the same way. For a repeated key the --set values replace the file's values.
Case parseCaseFile(const std::string& path, const Schema& schema,
                   const std::vector<std::string>& overrides = {});
// The same for a case held in memory (e.g. an embedded default case); `sourceName` stands for the
// file name in messages.
Case parseCaseText(const std::string& text, const std::string& sourceName, const Schema& schema,
                   const std::vector<std::string>& overrides = {});

}  // namespace shearjam::io
