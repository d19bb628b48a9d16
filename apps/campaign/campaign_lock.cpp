#include "apps/campaign/campaign_lock.hpp"

#include <fcntl.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace serene {

namespace {

std::string lock_path(const std::string& out) { return (std::filesystem::path(out) / kCampaignLockName).string(); }

}  // namespace

CampaignLock::CampaignLock(const std::string& out) : lock_(lock_path(out), O_RDWR | O_CREAT) {
  const std::string path = lock_path(out);
  if (lock_.outcome() == ExclusiveLock::Outcome::held_elsewhere)
    throw std::runtime_error("--out " + out + " is in use by another serene_campaign (it holds " + path +
                             "); wait for it to end, or stop it");
  if (lock_.outcome() == ExclusiveLock::Outcome::unsupported)
    throw std::runtime_error("cannot lock " + path + " (" + std::strerror(lock_.error()) +
                             "): the campaign folder must be on a file system with file locks");
}

}  // namespace serene
