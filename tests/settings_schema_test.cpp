// Each plug-in's settings schema (algorithms/bindings/setting.hpp) is the one
// definition of its settings: every entry has its flag on the command line,
// its value in config.json, and reads back from there unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/serene_settings.hpp"
#include "experiment/run/run_config.hpp"
#include "tasks/task_registry.hpp"

namespace serene {
namespace {

// A value of the entry off its default, as a flag's text; "" for a path,
// whose value must name a file.
std::string off_default(const SettingInfo& info) {
  switch (info.kind) {
    case SettingKind::whole: {
      const std::string least = info.range.substr(info.range.rfind(' ') + 1);
      const long minimum = std::stol(info.range.find("..") != std::string::npos ? info.range : least);
      return std::to_string(std::stol(info.default_text) == minimum ? minimum + 1 : minimum);
    }
    case SettingKind::real: return std::to_string(2 * std::stod(info.default_text));
    case SettingKind::choice:
      for (const std::string& choice : info.choices)
        if (choice != info.default_text) return choice;
      return "";
    case SettingKind::text: return "";
  }
  return "";
}

// Every setting the task binary takes, once (CMA-ME reads ME's --me-initial too).
std::vector<SettingInfo> every_entry(const TaskBinding& task) {
  std::vector<SettingInfo> entries = infos_of(shared_settings_schema());
  const auto add = [&entries](const SettingInfo& info) {
    for (const SettingInfo& known : entries)
      if (known.words.flag == info.words.flag) return;
    entries.push_back(info);
  };
  for (const AlgorithmBinding& binding : algorithm_bindings())
    for (const SettingInfo& info : infos_of(binding.settings)) add(info);
  for (const SettingInfo& info : infos_of(task.settings)) add(info);
  return entries;
}

TEST(SettingsSchema, EveryEntryIsAFlagOfEveryTaskBinary) {
  for (const std::string& name : built_task_names()) {
    SCOPED_TRACE(name);
    const TaskBinding task = make_task_binding(name);
    RunConfig config = default_run_config(task, RankWorld());
    CLI::App app;
    add_run_options(app, config, task);
    for (const SettingInfo& info : every_entry(task)) {
      const CLI::Option* option = nullptr;
      for (const CLI::Option* candidate : app.get_options({}))
        if (candidate->check_lname(info.words.flag.substr(2))) option = candidate;
      for (const CLI::App* group : app.get_subcommands({}))
        for (const CLI::Option* candidate : group->get_options())
          if (candidate->check_lname(info.words.flag.substr(2))) option = candidate;
      EXPECT_NE(option, nullptr) << info.words.flag;
    }
  }
}

TEST(SettingsSchema, AnEntryOfTwoAlgorithmsIsTheSameSetting) {
  std::map<std::string, std::string> place_of_flag;
  for (const AlgorithmBinding& binding : algorithm_bindings())
    for (const SettingInfo& info : infos_of(binding.settings)) {
      const std::string place = info.words.section + "/" + info.words.key + " " + info.words.help;
      const auto [known, added] = place_of_flag.emplace(info.words.flag, place);
      EXPECT_TRUE(added || known->second == place) << info.words.flag << " in " << binding.name;
    }
}

// Settings that hold only beside another's choice, each pass leaving one
// group out: a CVT's centroids, or a regular grid's cells.
const std::vector<std::set<std::string>> kLeftOutInTurn = {{"--cells"}, {"--grid", "--centroids"}};

TEST(SettingsSchema, EveryEntryOffItsDefaultRoundTripsThroughConfigJson) {
  for (const std::set<std::string>& left_out : kLeftOutInTurn)
    for (const std::string& name : built_task_names()) {
      const TaskBinding task = make_task_binding(name);
      ProblemInfo problem;
      problem.genome_size = 20;
      for (const AlgorithmBinding& algorithm : algorithm_bindings()) {
        SCOPED_TRACE(name + " " + algorithm.name + " without " + *left_out.begin());
        const auto off_default_here = [&left_out](const SettingInfo& info) {
          return left_out.count(info.words.flag) ? std::string() : off_default(info);
        };
        std::vector<std::string> flags = {"--algo", algorithm.name};
        std::vector<SettingInfo> read_here = infos_of(shared_settings_schema());
        for (const SettingInfo& info : infos_of(algorithm.settings)) read_here.push_back(info);
        for (const SettingInfo& info : infos_of(task.settings)) read_here.push_back(info);
        for (const SettingInfo& info : every_entry(task))
          if (!off_default_here(info).empty()) flags.insert(flags.end(), {info.words.flag, off_default_here(info)});
        RunConfig config = default_run_config(task, RankWorld());
        CLI::App app;
        add_run_options(app, config, task);
        std::vector<std::string> arguments(flags.rbegin(), flags.rend());
        app.parse(arguments);
        const nlohmann::json record = config_json(config, task, problem);
        RunConfig default_config = default_run_config(task, RankWorld());
        default_config.algorithm = algorithm.name;
        const nlohmann::json defaults = config_json(default_config, task, problem);
        for (const SettingInfo& info : read_here) {
          if (off_default_here(info).empty()) continue;
          const std::string part = std::find_if(task.settings.begin(), task.settings.end(),
                                                [&](const auto& setting) {
                                                  return setting.info.words.flag == info.words.flag;
                                                }) != task.settings.end()
                                       ? "task_settings"
                                       : "algorithm_settings";
          const nlohmann::json& section = section_of(record.at(part), info);
          ASSERT_TRUE(section.contains(info.words.key)) << info.words.flag;
          EXPECT_NE(section.at(info.words.key),
                    section_of(defaults.at(part), info).value(info.words.key, nlohmann::json()))
              << info.words.flag;
        }
        RunConfig read = default_run_config(task, RankWorld());
        read_result_settings(record, task, read);
        EXPECT_EQ(config_json(read, task, problem), record);
      }
    }
}

TEST(SettingsSchema, ASettingRecordedOnlyWhenSetReadsBackAsItsDefault) {
  const TaskBinding task = make_task_binding("redarm");
  RunConfig config = default_run_config(task, RankWorld());
  config.algorithm = "serene";
  config.own.get<SereneSettings>().parallel_emitters = 3;
  config.own.get<SereneSettings>().emitter_sigma_scale = EmitterSigmaScale::distance;
  const nlohmann::json older = config_json(default_run_config(task, RankWorld()), task, ProblemInfo{});
  EXPECT_FALSE(older.at("algorithm_settings").at("serene").contains("parallel_emitters"));
  EXPECT_FALSE(older.at("algorithm_settings").at("serene").contains("emitter_sigma_scale"));
  read_result_settings(older, task, config);  // a run of the builds before them
  EXPECT_EQ(config.own.value<SereneSettings>().parallel_emitters, 1u);
  EXPECT_EQ(config.own.value<SereneSettings>().emitter_sigma_scale, EmitterSigmaScale::per_gene);
}

TEST(SettingsSchema, AValueOutOfRangeIsRefusedNamingItsFlag) {
  AlgorithmSettings shared;
  shared.novelty_k = 0;
  try {
    check_shared_settings(shared);
    FAIL() << "accepted --novelty-k 0";
  } catch (const std::invalid_argument& refused) {
    EXPECT_STREQ(refused.what(), "--novelty-k must be at least 1 (got 0)");
  }
}

}  // namespace
}  // namespace serene

namespace serene {
namespace {

// Runs of the builds before the schema (tests/data/config_before_schema):
// their config.json reads back and is written again byte for byte, so such a
// run folder resumes and compares equal. Those builds recorded no version:
// the build's record ("version", "commit") is left out of the comparison, as
// a resume leaves it out.
TEST(SettingsSchema, AConfigJsonOfTheBuildsBeforeItIsRewrittenByteForByte) {
  const std::filesystem::path folder = std::filesystem::path(SERENE_TEST_DATA_DIR) / "config_before_schema";
  int files = 0;
  for (const auto& file : std::filesystem::directory_iterator(folder)) {
    SCOPED_TRACE(file.path().string());
    std::ifstream in(file.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const nlohmann::json record = nlohmann::json::parse(text);
    const TaskBinding task = make_task_binding(record.at("task").get<std::string>());
    RunConfig config = default_run_config(task, RankWorld());
    read_result_settings(record, task, config);
    record.at("threads").get_to(config.threads);
    record.at("ranks").get_to(config.ranks);
    ProblemInfo problem;
    const nlohmann::json& stored = record.at("problem");
    stored.at("genome_size").get_to(problem.genome_size);
    stored.at("bd_lower").get_to(problem.bd_lower);
    stored.at("bd_upper").get_to(problem.bd_upper);
    stored.at("reward_areas").get_to(problem.reward_areas);
    nlohmann::json written = config_json(config, task, problem);
    EXPECT_TRUE(written.contains("version"));
    written.erase("version");
    written.erase("commit");
    EXPECT_EQ(written.dump(2) + "\n", text);
    ++files;
  }
  EXPECT_EQ(files, 6);
}

}  // namespace
}  // namespace serene
