#include "shearjam/sweep/WorkerPool.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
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

std::vector<int> runPool(const std::vector<WorkerJob>& jobs, int parallel, const std::function<int()>& stopSignal) {
  if (parallel < 1) throw std::invalid_argument("runPool: at least one worker");
  std::vector<int> status(jobs.size(), -2);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  bool forwarded = false;
  while (true) {
    const int stop = stopSignal ? stopSignal() : 0;
    if (stop != 0 && !forwarded) {
      for (const auto& [pid, job] : running) kill(pid, stop);
      forwarded = true;
    }
    while (stop == 0 && next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const pid_t pid = start(jobs[next]);
      status[next] = -1;
      if (pid > 0) running[pid] = next;
      ++next;
    }
    if (running.empty()) break;
    // Polled rather than blocking, so that a stop request is seen (and passed on) at once.
    int raw = 0;
    const pid_t done = waitpid(-1, &raw, WNOHANG);
    if (done < 0) break;
    if (done == 0) {
      usleep(20000);
      continue;
    }
    const auto it = running.find(done);
    if (it == running.end()) continue;  // not one of ours
    status[it->second] = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    running.erase(it);
  }
  return status;
}

std::filesystem::path selfExecutable() { return std::filesystem::read_symlink("/proc/self/exe"); }

}  // namespace shearjam::app
