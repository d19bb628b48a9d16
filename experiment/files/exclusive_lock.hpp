#pragma once
// An exclusive flock() on a file or a folder, held while the object lives.
// The kernel releases it when the process ends, however it ends, so a killed
// holder never leaves it taken.
#include <string>

namespace serene {

class ExclusiveLock {
 public:
  enum class Outcome {
    locked,
    held_elsewhere,  // by another process, or another ExclusiveLock of this one
    unsupported,     // the file system cannot lock it (error(): errno)
  };

  // Opens `path` with `open_flags` (O_CREAT creates a file, 0644) and tries
  // the lock without waiting. Throws std::runtime_error if it cannot be opened.
  ExclusiveLock(const std::string& path, int open_flags);
  ~ExclusiveLock();
  ExclusiveLock(ExclusiveLock&& other) noexcept;
  ExclusiveLock(const ExclusiveLock&) = delete;
  ExclusiveLock& operator=(const ExclusiveLock&) = delete;
  ExclusiveLock& operator=(ExclusiveLock&&) = delete;

  Outcome outcome() const { return outcome_; }
  int error() const { return error_; }

 private:
  int fd_ = -1;  // open while locked
  Outcome outcome_ = Outcome::unsupported;
  int error_ = 0;
};

}  // namespace serene
