#pragma once
// Checks on the run folder, done before any work so that nothing is lost.
#include <string>

namespace serene {

// Creates `path` (and its parents) if needed and proves it writable. Refuses
// an existing non-empty folder unless `overwrite`. Throws std::runtime_error.
void prepare_output_dir(const std::string& path, bool overwrite);

// Refuses an existing file unless `overwrite`, and a missing parent folder.
void check_output_file(const std::string& path, bool overwrite);

}  // namespace serene
