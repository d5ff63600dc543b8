#pragma once
// Human documentation generated from the declarations, so it can never drift from the parser.
#include <string>

#include "shearjam/casefile/Schema.hpp"

namespace shearjam::io {

// Plain text listing every key (section, key, type, unit, default, range, help): what
// `shearjam case --schema` prints.
std::string schemaText(const Schema& schema);
// The content of docs/case-file.md: a short syntax reminder, then one table per section.
std::string schemaMarkdown(const Schema& schema);

}  // namespace shearjam::io
