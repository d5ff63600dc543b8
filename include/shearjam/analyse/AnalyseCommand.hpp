#pragma once
// The `shearjam analyse` command: a run folder's analysis recomputed from its files. Returns the process exit status; bad input throws InputError (exit status 2, reported by main).
#include <string>
#include <vector>

namespace shearjam::app {

int analyseCommand(const std::vector<std::string>& args);

}  // namespace shearjam::app
