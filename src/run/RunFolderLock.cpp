#include "shearjam/run/RunFolderLock.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "shearjam/core/Errors.hpp"

namespace shearjam::app {

RunFolderLock::RunFolderLock(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "run.lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) throw std::runtime_error("cannot create " + file.string() + ": " + std::strerror(errno));
  // A POSIX record lock, not flock: the kernel tells who holds it (F_GETLK), so the file needs no
  // content and a resume of a finished run changes no byte of the folder.
  struct flock lock {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  if (::fcntl(fd_, F_SETLK, &lock) == 0) return;
  const int error = errno;
  struct flock holder {};
  holder.l_type = F_WRLCK;
  holder.l_whence = SEEK_SET;
  const bool known = ::fcntl(fd_, F_GETLK, &holder) == 0 && holder.l_type != F_UNLCK;
  ::close(fd_);
  fd_ = -1;
  if (error != EACCES && error != EAGAIN)
    throw std::runtime_error("cannot lock " + file.string() + ": " + std::strerror(error));
  // Built by appending: GCC 12 gives a false -Wrestrict for "..." + std::string (PR 105329).
  std::string message = dir.string();
  message += " is in use by another shearjam process (pid ";
  message += known ? std::to_string(holder.l_pid) : "unknown";
  message += ", holding " + file.string() + "): wait for it to end or stop it, then try again";
  throw InputError(message);
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace shearjam::app
