#pragma once
// The `shearjam case` (the schema) and `shearjam generate` (an initial configuration) commands. Returns the process exit status; bad input throws InputError (exit status 2, reported by main).
#include <string>
#include <vector>

namespace shearjam::app {

int caseCommand(const std::vector<std::string>& args);
int generateCommand(const std::vector<std::string>& args);

}  // namespace shearjam::app
