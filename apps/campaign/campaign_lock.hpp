#pragma once
// The exclusive lock a campaign holds on its folder while it runs, so that a
// second campaign started on the same folder (resuming the runs the first
// one is writing, or starting at the same moment) is refused. It is an
// flock() on DIR/campaign.lock (ExclusiveLock), which the kernel releases
// when the process ends, however it ends; the file itself stays. Under MPI
// rank 0 alone holds it, for every rank: it decides for the campaign and ends last.
#include <string>

#include "experiment/files/exclusive_lock.hpp"

namespace serene {

inline constexpr const char* kCampaignLockName = "campaign.lock";

class CampaignLock {
 public:
  // Locks out/campaign.lock (the folder must exist). Throws
  // std::runtime_error if another process holds it, or if the file system
  // cannot lock it.
  explicit CampaignLock(const std::string& out);

 private:
  ExclusiveLock lock_;
};

}  // namespace serene
