// shearjam: stress-controlled simulations of dense non-Brownian suspensions. Dispatches to the
// subcommands and turns errors into one clear line and an exit status.
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "shearjam/analyse/AnalyseCommand.hpp"
#include "shearjam/cli/CaseCommand.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/core/Version.hpp"
#include "shearjam/run/RunCommand.hpp"
#include "shearjam/sweep/SweepCommand.hpp"

namespace {

const char* const kUsage =
    "usage: shearjam <command> [options]\n"
    "\n"
    "commands:\n"
    "  run [CASE.ini] [--set section.key=value ...] [--out DIR] [--overwrite] [--quiet]\n"
    "                 run a case (without CASE.ini: the embedded default, the paper's reversal test)\n"
    "  run --resume DIR\n"
    "                 continue an interrupted run (Ctrl-C, a kill, a wall-time limit) in DIR\n"
    "  generate [CASE.ini] [--set ...] --out FILE\n"
    "                 write the case's initial configuration to FILE\n"
    "  analyse DIR [--min-contacts K]\n"
    "                 recompute the analysis of a run from its files (analysis.json, summary.json)\n"
    "  sweep SWEEP.ini --out DIR [--jobs N]\n"
    "                 run every case of a sweep on N local workers and write DIR/sweep.tsv\n"
    "  case --schema  print every case-file key (--markdown: as docs/case-file.md)\n"
    "  --version      print the version\n"
    "  --help         this text; `shearjam <command> --help` for one command\n";

}  // namespace

int main(int argc, char** argv) {
  // Past a file-size limit (ulimit -f) a write should fail with EFBIG, reported like a full disk,
  // not kill the process with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  // A closed stdout or stderr (`shearjam run ... | head -n 1`, a terminal gone) must not end a
  // simulation: the writes to it fail (EPIPE) and the run goes on silently.
  std::signal(SIGPIPE, SIG_IGN);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::printf("shearjam %s\n", shearjam::versionString());
    return 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "run") return shearjam::app::runCommand(args);
    if (command == "generate") return shearjam::app::generateCommand(args);
    if (command == "analyse" || command == "analyze") return shearjam::app::analyseCommand(args);
    if (command == "case") return shearjam::app::caseCommand(args);
    if (command == "sweep") return shearjam::app::sweepCommand(args);
    std::fprintf(stderr, "shearjam: unknown command '%s'\n%s", command.c_str(), kUsage);
    return 2;
  } catch (const shearjam::InputError& e) {
    std::fprintf(stderr, "shearjam: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shearjam: failed: %s\n", e.what());
    return 1;
  }
}
