#pragma once
// Output files are written to a temporary name in the same folder and then
// renamed over the target, so a killed run never leaves a half-written file
// where a good one was.
#include <string>

namespace serene {

// Throws std::runtime_error naming the path if it cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

// The name whose temporary `name` is ("metrics.csv" for "metrics.csv.tmp-42"),
// or "" if `name` is not a temporary of write_file_atomically.
std::string temporary_target(const std::string& name);

// Removes the temporaries ("<name>.tmp-<pid>") that writers killed before
// their rename left in `dir`.
void remove_abandoned_temporaries(const std::string& dir);

}  // namespace serene
