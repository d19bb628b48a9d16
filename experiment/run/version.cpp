#include "experiment/run/version.hpp"

namespace serene {

// Defined in the file cmake/build_commit.cmake writes at every build: only
// that file changes with the commit.
extern const char* const kBuildCommit;

const std::string& project_version() {
  static const std::string version = SERENE_VERSION;
  return version;
}

const std::string& build_commit() {
  static const std::string commit = kBuildCommit;
  return commit;
}

std::string version_line(const std::string& program) {
  return program + " " + project_version() + (build_commit().empty() ? "" : " (commit " + build_commit() + ")");
}

void record_build(nlohmann::json& record) {
  record["version"] = project_version();
  if (!build_commit().empty()) record["commit"] = build_commit();
}

}  // namespace serene
