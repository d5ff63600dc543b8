#pragma once
// The options shared by the subcommands: an optional case file, --set overrides, --out, --quiet.
#include <optional>
#include <string>
#include <vector>

#include "shearjam/casefile/Case.hpp"

namespace shearjam::app {

struct CommandLine {
  std::optional<std::string> caseFile;
  std::vector<std::string> overrides;
  std::optional<std::string> out;
  std::optional<std::string> resume;
  // For the fault tests: raise a signal (INT, TERM, KILL) after this many steps, "N:SIGNAL".
  std::optional<std::string> raiseAfterSteps;
  bool overwrite = false;
  bool quiet = false;
  bool help = false;
  std::vector<std::string> positional;  // beyond the case file (analyse DIR)
};

// Flags a command does not take, and a flag with a value given twice, are input errors naming the flag.
CommandLine parseCommandLine(const std::vector<std::string>& args, const std::vector<std::string>& allowedFlags);

// The case of a command line: the case file or, without one, the embedded default case.
io::Case loadCase(const CommandLine& cl);

}  // namespace shearjam::app
