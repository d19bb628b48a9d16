#pragma once
// Where a data file the project ships (the maze bitmap, the ant model) is
// found: an installed binary looks in its prefix's share/serene (found from
// the executable's own location, so a moved prefix still works); a binary
// run from the build tree falls back to the file in the source tree.
#include <string>

namespace serene {

// <folder of the running executable>/<SERENE_ASSETS_FROM_BIN>/<name> if that
// file exists, else `source_tree_path`.
std::string find_asset(const std::string& name, const std::string& source_tree_path);

}  // namespace serene
