#include "shearjam/io/AtomicFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

namespace shearjam::io {

namespace {

// A streambuf over a POSIX file descriptor: std::filebuf offers no way to fsync, and without
// fsync a rename can survive a crash while the data it points at does not.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd), buffer_(1 << 16) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }

  int error() const { return error_; }  // errno of the first failed write, 0 if none

 protected:
  int_type overflow(int_type c) override {
    if (!writeOut()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }

  int sync() override { return writeOut() ? 0 : -1; }

 private:
  bool writeOut() {
    const char* data = pbase();
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    while (left > 0 && error_ == 0) {
      const ssize_t written = ::write(fd_, data, left);
      if (written < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
      } else {
        data += written;
        left -= static_cast<std::size_t>(written);
      }
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return error_ == 0;
  }

  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
};

std::atomic<unsigned> temporaryCounter{0};

std::runtime_error writeFailure(const std::filesystem::path& target, const std::string& what, int error) {
  return std::runtime_error("cannot write " + target.string() + ": " + what +
                            (error != 0 ? std::string(": ") + std::strerror(error) : std::string()));
}

// Makes the rename itself durable; a failure here loses nothing already visible, so it is ignored.
void syncDirectory(const std::filesystem::path& directory) {
  const int fd = ::open(directory.empty() ? "." : directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

class AtomicOutputFile::Impl {
 public:
  explicit Impl(std::filesystem::path targetPath) : target(std::move(targetPath)) {
    if (!target.has_filename()) throw writeFailure(target, "not a file name", 0);
    // A name of our own rather than mkstemp: mkstemp creates mode 0600, while the final file
    // should get the usual 0666 less the umask, which open() applies for us.
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
      temporary = target;
      // Hidden, and named after the target so a leftover from a killed run is recognisable.
      std::string name(1, '.');
      name += target.filename().string();
      name += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(temporaryCounter.fetch_add(1));
      temporary.replace_filename(name);
      fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd < 0 && errno != EEXIST) throw writeFailure(target, "cannot create the temporary file", errno);
    }
    if (fd < 0) throw writeFailure(target, "cannot create a temporary file with a fresh name", EEXIST);
    buffer = std::make_unique<DescriptorBuffer>(fd);
  }

  ~Impl() { discard(); }

  void discard() noexcept {
    if (fd >= 0) ::close(fd);
    fd = -1;
    if (!committed && !temporary.empty()) ::unlink(temporary.c_str());
    temporary.clear();
  }

  std::filesystem::path target, temporary;
  int fd = -1;
  std::unique_ptr<DescriptorBuffer> buffer;
  bool committed = false, finished = false;
};

AtomicOutputFile::AtomicOutputFile(std::filesystem::path target)
    : std::ostream(nullptr), impl_(std::make_unique<Impl>(std::move(target))) {
  rdbuf(impl_->buffer.get());
}

// The stream must not point at the buffer while Impl destroys it.
AtomicOutputFile::~AtomicOutputFile() { rdbuf(nullptr); }

void AtomicOutputFile::commit() {
  if (impl_->finished) throw std::logic_error("AtomicOutputFile::commit called twice for " + impl_->target.string());
  impl_->finished = true;
  const bool streamOk = static_cast<bool>(flush());
  // Nothing may be written after this point, whatever happens below.
  rdbuf(nullptr);
  setstate(std::ios::badbit);
  const auto fail = [this](const std::string& what, int error) {
    impl_->discard();
    return writeFailure(impl_->target, what, error);
  };
  if (!streamOk || impl_->buffer->error() != 0) throw fail("writing failed", impl_->buffer->error());
  if (::fsync(impl_->fd) != 0) throw fail("fsync failed", errno);
  const int fd = impl_->fd;
  impl_->fd = -1;
  if (::close(fd) != 0) throw fail("close failed", errno);
  if (std::rename(impl_->temporary.c_str(), impl_->target.c_str()) != 0)
    throw fail("cannot rename the temporary file over it", errno);
  impl_->committed = true;
  syncDirectory(impl_->target.parent_path());
}

const std::filesystem::path& AtomicOutputFile::target() const { return impl_->target; }
const std::filesystem::path& AtomicOutputFile::temporaryPath() const { return impl_->temporary; }

void writeFileAtomically(const std::filesystem::path& target, std::string_view content) {
  AtomicOutputFile out(target);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.commit();
}

}  // namespace shearjam::io
