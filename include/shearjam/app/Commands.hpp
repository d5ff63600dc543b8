#pragma once
// The shearjam subcommands. Each returns the process exit status; bad input throws InputError
// (exit status 2, reported by main).
#include <string>
#include <vector>

namespace shearjam::app {

int runCommand(const std::vector<std::string>& args);
int generateCommand(const std::vector<std::string>& args);
int analyseCommand(const std::vector<std::string>& args);
int caseCommand(const std::vector<std::string>& args);
int sweepCommand(const std::vector<std::string>& args);

}  // namespace shearjam::app
