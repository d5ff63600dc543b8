#pragma once
// Every case-file key of shearjam, declared once: name, type, unit, default, range, help. The
// parser, the validation, `shearjam case --schema` and docs/case-file.md all come from here.
#include "shearjam/io/Schema.hpp"

namespace shearjam::app {

const io::Schema& caseSchema();

// The embedded default case: the paper's shear-reversal test (Fig. 2) at phi = 0.77, mu = inf.
extern const char* const kDefaultCase;

}  // namespace shearjam::app
