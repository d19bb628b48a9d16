#pragma once
// What a campaign finds in a run folder, and so what it does with it.
#include <string>

namespace serene {

enum class RunFolderState {
  absent,     // nothing yet: start the run
  complete,   // summary.json: skip it
  resumable,  // checkpoint.bin but no summary.json: continue with --resume
  partial,    // anything else: start again with --overwrite
};

RunFolderState run_folder_state(const std::string& folder);

// Removes the temporary files (NAME.tmp-PID) a killed run may have left, so a
// restarted run ends with the same files as an uninterrupted one.
void remove_leftover_temporaries(const std::string& folder);

}  // namespace serene
