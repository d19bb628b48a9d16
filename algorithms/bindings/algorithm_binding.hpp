#pragma once
// An algorithm as the experiment harness sees it, the counterpart of a
// task's TaskBinding: its --algo name, its settings (their flags, checks and
// part of config.json come from their entries, settings_schema.hpp), and how
// to build it. Its settings live in the run's PluginSettings; the shared ones
// (seed, population, sigma, ...) are AlgorithmSettings. registry.cpp lists
// every binding.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/algorithm.hpp"
#include "algorithms/bindings/settings_schema.hpp"
#include "engine/plugin_settings.hpp"

namespace serene {

struct AlgorithmBinding {
  std::string name;  // --algo
  // The settings it reads beyond the shared ones: its own, and any it reads
  // from another algorithm (CMA-ME seeds its grid with ME's --me-initial).
  SettingsSchema<PluginSettings> settings;
  // Checks across settings, beyond each one's own range; throws
  // std::invalid_argument naming the flag.
  std::function<void(const PluginSettings& own)> check = [](const PluginSettings&) {};
  // What config.json's "algorithm_settings" records beyond the settings, as
  // they resolve for `problem` (SERENE's stagnation window, the grid's cells).
  std::function<void(const PluginSettings& own, const ProblemInfo& problem, nlohmann::json& algorithm_settings)>
      resolve = [](const PluginSettings&, const ProblemInfo&, nlohmann::json&) {};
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

// The settings every algorithm reads (--pop-size, --sigma, ...), kept in
// AlgorithmSettings; config.json has them at the top of "algorithm_settings".
const SettingsSchema<AlgorithmSettings>& shared_settings_schema();

// The algorithm's settings, as resolved for `problem`, into config.json's
// "algorithm_settings"; read_algorithm_settings takes them back.
void describe_algorithm_settings(const AlgorithmBinding& binding, const PluginSettings& own,
                                 const ProblemInfo& problem, nlohmann::json& algorithm_settings);
void read_algorithm_settings(const AlgorithmBinding& binding, const nlohmann::json& algorithm_settings,
                             PluginSettings& own);
// Each setting's check, then the binding's own.
void check_algorithm_settings(const AlgorithmBinding& binding, const PluginSettings& own);

// Every algorithm, in the order --algo lists them.
const std::vector<AlgorithmBinding>& algorithm_bindings();
std::vector<std::string> algorithm_names();
// --algo's default.
std::string default_algorithm_name();
// Throws std::invalid_argument naming the valid choices for an unknown name.
const AlgorithmBinding& find_algorithm(const std::string& name);

}  // namespace serene
