#pragma once
// The case-file schema: the sections are declared here, every key by the component that reads it
// (name, type, unit, default, range, help, declared once). The parser, the validation,
// `shearjam case --schema` and docs/case-file.md all come from it.
#include "shearjam/casefile/Schema.hpp"

namespace shearjam::app {

const io::Schema& caseSchema();

// The embedded default case: the paper's shear-reversal test (Fig. 2) at phi = 0.77, mu = inf.
extern const char* const kDefaultCase;

}  // namespace shearjam::app
