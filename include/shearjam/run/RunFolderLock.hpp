#pragma once
// One process per run folder: `shearjam run` and `run --resume` hold a lock on DIR/run.lock while
// they work on DIR, so that two processes never write the same run (a resume started twice by a
// scheduler's retry, a sweep and a hand-started resume). It is a POSIX record lock (fcntl), which
// names its holder's pid to whoever is refused. The kernel releases it when the process ends,
// however it ends (SIGKILL, power loss), so a lock is never stale; the empty file stays and is
// never removed (removing it while held would let a second process lock a new file of the same
// name). A record lock belongs to the process: nothing else in it may open and close run.lock.
#include <filesystem>

namespace shearjam::app {

class RunFolderLock {
 public:
  // Takes DIR/run.lock. InputError naming the folder and the holder's pid when another process
  // holds it; std::runtime_error when the file cannot be created.
  explicit RunFolderLock(const std::filesystem::path& dir);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace shearjam::app
