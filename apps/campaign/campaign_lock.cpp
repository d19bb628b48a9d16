#include "apps/campaign/campaign_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace serene {

CampaignLock::CampaignLock(const std::string& out) {
  const std::string path = (std::filesystem::path(out) / kCampaignLockName).string();
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot create the lock file " + path + ": " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  const int error = errno;
  close(fd_);
  if (error == EWOULDBLOCK)
    throw std::runtime_error("--out " + out + " is in use by another serene_campaign (it holds " + path +
                             "); wait for it to end, or stop it");
  throw std::runtime_error("cannot lock " + path + " (" + std::strerror(error) +
                           "): the campaign folder must be on a file system with file locks");
}

CampaignLock::CampaignLock(CampaignLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

CampaignLock::~CampaignLock() {
  if (fd_ >= 0) close(fd_);
}

}  // namespace serene
