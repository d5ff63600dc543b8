#pragma once
// Output files that appear complete or not at all: the content goes to a temporary file in the
// target's directory, is flushed and fsync'ed, and only then renamed over the target (rename is
// atomic within one file system). A crash or an error never leaves a partial file under the final
// name, so a reader (or --resume) never sees half a checkpoint.
#include <filesystem>
#include <memory>
#include <ostream>
#include <string_view>

namespace shearjam::io {

// Throws std::runtime_error naming `target` on any failure, after removing the temporary.
void writeFileAtomically(const std::filesystem::path& target, std::string_view content);

// An ostream onto the temporary; commit() publishes it under the target name.
class AtomicOutputFile : public std::ostream {
 public:
  // Creates the temporary now; std::runtime_error naming `target` if that fails (e.g. the
  // directory does not exist).
  explicit AtomicOutputFile(std::filesystem::path target);
  // Without a successful commit() the temporary is removed.
  ~AtomicOutputFile() override;
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  // Flush, fsync, rename over the target. Throws std::runtime_error naming the target (and
  // removes the temporary) if anything failed, including an earlier write or a stream left in a
  // failed state; std::logic_error if called twice. The stream accepts no writes afterwards.
  void commit();

  const std::filesystem::path& target() const;
  const std::filesystem::path& temporaryPath() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shearjam::io
