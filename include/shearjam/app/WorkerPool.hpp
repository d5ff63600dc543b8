#pragma once
// Runs commands as child processes, at most `jobs` at a time (the local side of a sweep).
#include <filesystem>
#include <string>
#include <vector>

namespace shearjam::app {

struct WorkerJob {
  std::vector<std::string> argv;  // argv[0] is the program
  std::filesystem::path log;      // stdout and stderr of the child
};

// The exit status of each job, in the order given (-1 when a child did not exit normally or could
// not be started). Returns when every job has ended.
std::vector<int> runPool(const std::vector<WorkerJob>& jobs, int parallel);

// This executable (for workers that run shearjam again).
std::filesystem::path selfExecutable();

}  // namespace shearjam::app
