#pragma once
// The case-file schema: the sections and the [effects] switches are declared here, every other key
// by the component that owns it (name, type, unit, default, range, help, declared once). The
// parser, the validation, `shearjam case --schema` and docs/case-file.md all come from it.
#include "shearjam/io/Schema.hpp"

namespace shearjam::app {

const io::Schema& caseSchema();

// The embedded default case: the paper's shear-reversal test (Fig. 2) at phi = 0.77, mu = inf.
extern const char* const kDefaultCase;

}  // namespace shearjam::app
