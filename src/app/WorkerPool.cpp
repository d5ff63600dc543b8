#include "shearjam/app/WorkerPool.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <map>
#include <stdexcept>

namespace shearjam::app {

namespace {

pid_t start(const WorkerJob& job) {
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;  // the parent (or -1)
  // The child: only async-signal-safe calls until exec.
  const int fd = open(job.log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  execv(argv[0], argv.data());
  _exit(127);
}

}  // namespace

std::vector<int> runPool(const std::vector<WorkerJob>& jobs, int parallel) {
  if (parallel < 1) throw std::invalid_argument("runPool: at least one worker");
  std::vector<int> status(jobs.size(), -1);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const pid_t pid = start(jobs[next]);
      if (pid > 0) running[pid] = next;
      ++next;
    }
    if (running.empty()) continue;
    int raw = 0;
    const pid_t done = waitpid(-1, &raw, 0);
    if (done < 0) break;
    const auto it = running.find(done);
    if (it == running.end()) continue;  // not one of ours
    status[it->second] = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    running.erase(it);
  }
  return status;
}

std::filesystem::path selfExecutable() { return std::filesystem::read_symlink("/proc/self/exe"); }

}  // namespace shearjam::app
