#pragma once
// The `shearjam run` command: one case, in checkpointed segments, into one run folder. Returns the process exit status; bad input throws InputError (exit status 2, reported by main).
#include <string>
#include <vector>

namespace shearjam::app {

int runCommand(const std::vector<std::string>& args);

}  // namespace shearjam::app
