#pragma once
// Which build wrote a run: the project's version (the file VERSION, CMake's
// project version) and, for a build from a git checkout, its commit. Every
// binary's --version prints them, config.json records them (docs/cli.md,
// "Run folder"), serene.__version__ is the same version.
#include <nlohmann/json.hpp>
#include <string>

namespace serene {

// "0.1.0".
const std::string& project_version();
// The commit's 40 hex digits, "-dirty" appended when the checkout had changes
// to tracked files; empty for a build outside a checkout.
const std::string& build_commit();
// What --version prints: "<program> 0.1.0 (commit <commit>)", or without the
// parenthesis when the commit is not known.
std::string version_line(const std::string& program);
// Adds "version" and, when known, "commit" to a config.json record.
void record_build(nlohmann::json& record);

}  // namespace serene
