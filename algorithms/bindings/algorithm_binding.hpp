#pragma once
// An algorithm as the experiment harness sees it, the counterpart of a
// task's TaskBinding: its --algo name, its own flags and their checks, its
// part of config.json, and how to build it. Its settings live in the run's
// PluginSettings; the shared ones (seed, population, sigma, ...) are
// AlgorithmSettings. registry.cpp lists every binding.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/algorithm.hpp"
#include "engine/plugin_settings.hpp"

namespace serene {

struct AlgorithmBinding {
  std::string name;  // --algo
  // Registers the algorithm's flags, bound to its settings in `own`.
  std::function<void(CLI::App& app, PluginSettings& own)> add_options = [](CLI::App&, PluginSettings&) {};
  // Throws std::invalid_argument, naming the flag, for a setting it cannot run with.
  std::function<void(const PluginSettings& own)> check = [](const PluginSettings&) {};
  // Adds its settings, as resolved for `problem`, to config.json's
  // "algorithm_settings"; `read` takes them back from there.
  std::function<void(const PluginSettings& own, const ProblemInfo& problem, nlohmann::json& algorithm_settings)>
      describe = [](const PluginSettings&, const ProblemInfo&, nlohmann::json&) {};
  std::function<void(const nlohmann::json& algorithm_settings, PluginSettings& own)> read =
      [](const nlohmann::json&, PluginSettings&) {};
  // Builds the algorithm; may throw std::invalid_argument.
  std::function<std::unique_ptr<Algorithm>(const AlgorithmSettings& shared, const PluginSettings& own,
                                           std::size_t genome_size)>
      make;
};

// The binding of an algorithm with no settings beyond the shared ones.
template <typename SearchAlgorithm>
AlgorithmBinding shared_settings_only(std::string name) {
  AlgorithmBinding binding;
  binding.name = std::move(name);
  binding.make = [](const AlgorithmSettings& shared, const PluginSettings&, std::size_t genome_size) {
    return std::unique_ptr<Algorithm>(new SearchAlgorithm(shared, genome_size));
  };
  return binding;
}

// Every algorithm, in the order --algo lists them.
const std::vector<AlgorithmBinding>& algorithm_bindings();
std::vector<std::string> algorithm_names();
// --algo's default.
std::string default_algorithm_name();
// Throws std::invalid_argument naming the valid choices for an unknown name.
const AlgorithmBinding& find_algorithm(const std::string& name);

}  // namespace serene
