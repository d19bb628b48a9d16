#include "experiment/files/exclusive_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace serene {

ExclusiveLock::ExclusiveLock(const std::string& path, int open_flags) {
  fd_ = open(path.c_str(), open_flags | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path + " to lock it: " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) == 0) {
    outcome_ = Outcome::locked;
    return;
  }
  error_ = errno;
  outcome_ = error_ == EWOULDBLOCK ? Outcome::held_elsewhere : Outcome::unsupported;
  close(fd_);
  fd_ = -1;
}

ExclusiveLock::ExclusiveLock(ExclusiveLock&& other) noexcept
    : fd_(other.fd_), outcome_(other.outcome_), error_(other.error_) {
  other.fd_ = -1;
}

ExclusiveLock::~ExclusiveLock() {
  if (fd_ >= 0) close(fd_);
}

}  // namespace serene
