#pragma once
// The version that outputs carry (run.json, `shearjam --version`): git describe at configure time.
// Defined in one generated source file, so that a new commit recompiles that file alone.

namespace shearjam {

const char* versionString();

}  // namespace shearjam
