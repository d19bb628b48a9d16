#pragma once
// What a run records of a file it reads again by its path (a map of one's
// own): a hash of the file's bytes, so that a resume or a campaign can tell
// the file changed since, instead of finishing on another one.
#include <string>

namespace serene {

// The hash of the file's content, as 16 hex digits (hash_bytes). Throws
// std::runtime_error if the file cannot be read.
std::string content_hash(const std::string& path);

}  // namespace serene
