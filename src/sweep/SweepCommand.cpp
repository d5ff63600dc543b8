// shearjam sweep: expand a sweep file into one case per run (manifest.tsv), run the unfinished
// runs on a pool of local worker processes, and aggregate every summary into sweep.tsv. Finished
// runs are skipped and interrupted ones resumed from their checkpoints, so running the same sweep
// again continues it. On a cluster, --plan-only writes the manifest, each element of a Slurm job
// array runs --task K (scripts/slurm-sweep.sh), and --aggregate writes the table.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "shearjam/casefile/CaseParser.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/io/NumberText.hpp"
#include "shearjam/io/TextFile.hpp"
#include "shearjam/run/CaseSchema.hpp"
#include "shearjam/run/CommandLine.hpp"
#include "shearjam/run/RunCommand.hpp"
#include "shearjam/run/StopSignals.hpp"
#include "shearjam/sweep/SweepCommand.hpp"
#include "shearjam/sweep/SweepPlan.hpp"
#include "shearjam/sweep/SweepTable.hpp"
#include "shearjam/sweep/WorkerPool.hpp"

namespace shearjam::app {
namespace fs = std::filesystem;

namespace {

const char* const kSweepHelp =
    "usage: shearjam sweep SWEEP.ini --out DIR [--jobs N] [--plan-only]\n"
    "       shearjam sweep --task K --out DIR\n"
    "       shearjam sweep --aggregate --out DIR\n"
    "Expands the lists of SWEEP.ini's [sweep] section (particles, area_fraction, friction, seed; case =\n"
    "the base case, set = section.key=value for every run) into DIR/manifest.tsv and DIR/cases/, runs\n"
    "every unfinished run with N worker processes (default 1; finished runs are skipped, interrupted\n"
    "ones resumed) and writes DIR/sweep.tsv, one row per run and stage. --plan-only writes the\n"
    "manifest only (for a job array); --task K runs task K of DIR's manifest; --aggregate writes\n"
    "DIR/sweep.tsv from the runs finished so far.\n";

// A flag's whole-number value among the positionals parseCommandLine hands back.
std::optional<int> intFlag(std::vector<std::string>& positional, const std::string& flag, int lo, int hi) {
  for (std::size_t k = 0; k < positional.size(); ++k) {
    if (positional[k] != flag) continue;
    const auto v = k + 1 < positional.size() ? io::parseReal(positional[k + 1]) : std::nullopt;
    if (!v || *v != std::floor(*v) || *v < lo || *v > hi)
      throw InputError("sweep: " + flag + " needs a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
    positional.erase(positional.begin() + k, positional.begin() + k + 2);
    return static_cast<int>(*v);
  }
  return std::nullopt;
}

bool takeFlag(std::vector<std::string>& positional, const std::string& flag) {
  const auto it = std::find(positional.begin(), positional.end(), flag);
  if (it == positional.end()) return false;
  positional.erase(it);
  return true;
}

bool finished(const fs::path& run) {
  const RunState state = runState(run);
  return state == RunState::Done || state == RunState::Failed;
}

// One task, in this process: skipped when finished (a numerical failure would fail again),
// resumed when a checkpoint is there, otherwise run afresh.
int runTask(const fs::path& dir, const SweepTask& t) {
  const fs::path run = taskRun(dir, t);
  const RunState state = runState(run);
  if (state == RunState::Done) return 0;
  if (state == RunState::Failed) return 3;
  if (fs::exists(run / "checkpoint.json") && fs::exists(run / "run.json"))
    return runCommand({"--resume", run.string(), "--quiet"});
  return runCommand({taskCase(dir, t).string(), "--out", run.string(), "--quiet"});
}

// sweep.tsv, and what it holds on stderr.
SweepTableCounts writeAndReportTable(const fs::path& dir, const std::vector<SweepTask>& tasks) {
  const SweepTableCounts n = writeSweepTable(dir, tasks);
  std::fprintf(stderr, "%s: %d runs done, %d failed, %d interrupted, %d missing\n", (dir / "sweep.tsv").c_str(), n.done,
               n.failed, n.interrupted, n.missing);
  return n;
}

// Whether the case written for a run earlier has the values the sweep gives now. Compared as
// values under today's schema, not as text: a later version that declares a new key writes it
// into every resolved case, and an earlier run read with it gets the key's default, which is what
// it ran with (a key the schema no longer knows makes the old case unreadable: changed).
bool sameCase(const std::string& oldText, const std::string& name, const std::string& newText) {
  try {
    return io::parseCaseText(oldText, name, caseSchema(), {}).sameValues(io::parseCaseText(newText, name, caseSchema(), {}));
  } catch (const InputError&) {
    return false;
  }
}

// A run whose case changed since its results were written must not be taken as finished.
void refuseChangedCases(const fs::path& dir, const std::vector<SweepTask>& tasks) {
  for (const SweepTask& t : tasks) {
    const fs::path c = taskCase(dir, t);
    if (!fs::exists(c) || !fs::exists(taskRun(dir, t) / "run.json")) continue;
    if (!sameCase(io::readTextFile(c, "sweep case"), t.name, t.caseText))
      throw InputError(dir.string() + ": the run " + t.name +
                       " has results for another case than the sweep file gives now; use a new --out");
  }
}

}  // namespace

int sweepCommand(const std::vector<std::string>& args) {
  const CommandLine cl = parseCommandLine(args, {"--out", "--jobs", "--task", "--plan-only", "--aggregate"});
  if (cl.help) {
    std::fputs(kSweepHelp, stdout);
    return 0;
  }
  std::vector<std::string> rest = cl.positional;
  const std::optional<int> jobs = intFlag(rest, "--jobs", 1, 1024), task = intFlag(rest, "--task", 0, 100000000);
  const bool planOnly = takeFlag(rest, "--plan-only"), aggregate = takeFlag(rest, "--aggregate");
  if (!rest.empty()) throw InputError("sweep: unexpected argument '" + rest[0] + "'");
  if (!cl.out) throw InputError("sweep: --out DIR is required");
  const fs::path dir = *cl.out;

  if (task || aggregate) {
    if (cl.caseFile) throw InputError("sweep: --task and --aggregate read DIR's manifest; give no sweep file");
    const std::vector<SweepTask> tasks = readManifest(dir);
    if (task) {
      if (*task >= static_cast<int>(tasks.size()))
        throw InputError("sweep: --task " + std::to_string(*task) + ": the manifest has " + std::to_string(tasks.size()) + " tasks");
      return runTask(dir, tasks[*task]);
    }
    writeAndReportTable(dir, tasks);
    return 0;
  }

  if (!cl.caseFile) throw InputError("sweep: give the sweep file (SWEEP.ini)");
  const std::vector<SweepTask> tasks = expandSweep(*cl.caseFile);  // every input error before any work
  refuseChangedCases(dir, tasks);
  writeManifest(dir, tasks);
  if (planOnly) {
    std::printf("%zu\n", tasks.size());  // the array size for a job array: --array=0-(n-1)
    return 0;
  }
  std::vector<WorkerJob> work;
  const std::string self = selfExecutable().string();
  for (const SweepTask& t : tasks)
    if (!finished(taskRun(dir, t)))
      work.push_back({{self, "sweep", "--task", std::to_string(t.index), "--out", dir.string()},
                      dir / "logs" / (t.name + ".log")});
  std::fprintf(stderr, "sweep: %zu runs, %zu to run with %d workers\n", tasks.size(), work.size(), jobs.value_or(1));
  // A stop request (Ctrl-C, SIGTERM, a scheduler's SIGHUP or SIGXCPU) goes to the running workers,
  // which stop gracefully; no further run starts, and the table says where the sweep stopped.
  StopSignals signals;
  const std::vector<int> status = runPool(work, jobs.value_or(1), [] { return StopSignals::received(); });
  if (const int signal = StopSignals::received()) {
    const SweepTableCounts n = writeAndReportTable(dir, tasks);
    std::size_t notStarted = 0;
    for (int s : status) notStarted += s == -2;
    std::fprintf(stderr,
                 "sweep: stopped by %s: %d runs done, %d failed, %d interrupted, %zu not started (of %zu); "
                 "the same command continues the sweep\n",
                 stopSignalName(signal), n.done, n.failed, n.interrupted, notStarted, tasks.size());
    return exitStatusFor(signal);
  }
  for (std::size_t k = 0; k < work.size(); ++k)
    if (status[k] != 0)
      std::fprintf(stderr, "sweep: task %s ended with status %d (log in %s)\n", work[k].argv[3].c_str(), status[k],
                   work[k].log.c_str());
  const SweepTableCounts n = writeAndReportTable(dir, tasks);
  return n.done + n.failed == static_cast<int>(tasks.size()) ? 0 : 1;
}

}  // namespace shearjam::app
