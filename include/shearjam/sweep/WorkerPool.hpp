#pragma once
// Runs commands as child processes, at most `jobs` at a time (the local side of a sweep).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace shearjam::app {

struct WorkerJob {
  std::vector<std::string> argv;  // argv[0] is the program
  std::filesystem::path log;      // stdout and stderr of the child
};

// The exit status of each job, in the order given (-1 when a child did not exit normally or could
// not be started, -2 when it was never started). Returns when every started job has ended.
// `stopSignal` (if given) is polled: once it returns a signal number, no further job starts and
// the running ones get that signal (they stop gracefully and keep their checkpoints; a child that
// already had it from the terminal's process group counts the repeat as the same request).
std::vector<int> runPool(const std::vector<WorkerJob>& jobs, int parallel, const std::function<int()>& stopSignal = {});

// This executable (for workers that run shearjam again).
std::filesystem::path selfExecutable();

}  // namespace shearjam::app
