// The campaign's grid: parsing --seeds, --budget and the name lists, the run
// order and worker share, reconciling with campaign.json, and what a run
// folder's files make the campaign do.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "apps/campaign/campaign_grid.hpp"
#include "apps/campaign/run_command.hpp"
#include "apps/campaign/run_folder.hpp"
#include "apps/campaign/worker_share.hpp"
#include "tasks/task_registry.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using Seeds = std::vector<std::uint64_t>;
using Names = std::vector<std::string>;
const Names kTasks = {"redarm", "hardmaze", "curling", "antmaze"};

// The call throws std::invalid_argument whose message contains `what`.
template <typename Call>
void expect_refused(Call call, const std::string& what) {
  try {
    call();
    ADD_FAILURE() << "accepted; expected an error naming " << what;
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(what), std::string::npos) << error.what();
  }
}

TEST(CampaignGrid, SeedsTakeRangesListsAndMixes) {
  EXPECT_EQ(parse_seeds("1-5"), (Seeds{1, 2, 3, 4, 5}));
  EXPECT_EQ(parse_seeds("1,3,7"), (Seeds{1, 3, 7}));
  EXPECT_EQ(parse_seeds("7,1-3"), (Seeds{7, 1, 2, 3}));
  EXPECT_EQ(parse_seeds("4"), (Seeds{4}));
  EXPECT_EQ(parse_seeds("0-0"), (Seeds{0}));
}

TEST(CampaignGrid, BadSeedsAreRefusedNamingTheFlag) {
  for (const char* text : {"", "a", "1,,2", "1-", "-2", "1.5", "1 2", "+3"})
    expect_refused([&] { parse_seeds(text); }, "--seeds");
  expect_refused([] { parse_seeds("5-1"); }, "ends before it starts");
  expect_refused([] { parse_seeds("1-3,2"); }, "seed 2 is listed twice");
  expect_refused([] { parse_seeds("1-100000"); }, "more than");
}

TEST(CampaignGrid, BudgetAppliesToEveryTaskOrPerTask) {
  EXPECT_EQ(parse_budgets("100000", {"redarm", "curling"}, kTasks),
            (std::map<std::string, long>{{"redarm", 100000}, {"curling", 100000}}));
  EXPECT_EQ(parse_budgets("redarm=100000,antmaze=2000", {"redarm", "antmaze"}, kTasks),
            (std::map<std::string, long>{{"redarm", 100000}, {"antmaze", 2000}}));
  // A plain number is the default of the tasks not named; names of tasks
  // outside --tasks are allowed (one budget string for several grids).
  EXPECT_EQ(parse_budgets("50000,antmaze=2000", {"redarm", "antmaze"}, kTasks),
            (std::map<std::string, long>{{"redarm", 50000}, {"antmaze", 2000}}));
  EXPECT_EQ(parse_budgets("redarm=10,hardmaze=20", {"redarm"}, kTasks), (std::map<std::string, long>{{"redarm", 10}}));
}

TEST(CampaignGrid, BadBudgetsAreRefused) {
  const Names tasks = {"redarm", "hardmaze"};
  for (const char* text : {"0", "-5", "abc", "1e5", "redarm=", "redarm=0", ""})
    expect_refused([&] { parse_budgets(text, tasks, kTasks); }, "--budget");
  expect_refused([&] { parse_budgets("maze=10,100", tasks, kTasks); }, "unknown task 'maze'");
  expect_refused([&] { parse_budgets("redarm=10", tasks, kTasks); }, "no budget for task hardmaze");
  expect_refused([&] { parse_budgets("redarm=10,redarm=20,5", tasks, kTasks); }, "two budgets");
  expect_refused([&] { parse_budgets("10,20", tasks, kTasks); }, "two budgets");
}

TEST(CampaignGrid, NameListsRefuseUnknownEmptyAndRepeatedNames) {
  EXPECT_EQ(parse_name_list("--algos", "ns,serene", {"serene", "ns", "rnd"}), (Names{"ns", "serene"}));
  expect_refused([] { parse_name_list("--algos", "ns,foo", {"serene", "ns"}); }, "--algos: unknown name 'foo'");
  expect_refused([] { parse_name_list("--tasks", "redarm,,curling", kTasks); }, "--tasks: empty name");
  expect_refused([] { parse_name_list("--tasks", "redarm,redarm", kTasks); }, "listed twice");
}

TEST(CampaignGrid, RunFlagsTheCampaignSetsAreRefused) {
  check_run_arguments({"--sigma", "0.1", "--metrics-every=500"});
  for (const char* flag : {"--seed", "--out=x", "--budget", "--threads", "--overwrite", "--resume", "--algo"})
    expect_refused([&] { check_run_arguments({flag, "1"}); }, "set by the campaign");
}

CampaignGrid small_grid() {
  CampaignGrid grid;
  grid.tasks = {"redarm", "curling"};
  grid.algorithms = {"ns", "rnd"};
  grid.seeds = {3, 1};
  grid.budgets = {{"redarm", 1000}, {"curling", 200}};
  return grid;
}

TEST(CampaignGrid, ExpandOrdersRunsByTaskThenAlgorithmThenSeed) {
  const std::vector<RunSpec> runs = expand(small_grid());
  ASSERT_EQ(runs.size(), 8u);
  EXPECT_EQ(runs[0].task + runs[0].algorithm + std::to_string(runs[0].seed), "redarmns3");
  EXPECT_EQ(runs[1].seed, 1u);
  EXPECT_EQ(runs[2].algorithm, "rnd");
  EXPECT_EQ(runs[4].task, "curling");
  EXPECT_EQ(runs[4].budget, 200);
  EXPECT_EQ(runs[0].budget, 1000);
}

TEST(CampaignGrid, WorkerShareGivesEveryRunToExactlyOneWorker) {
  for (int workers : {1, 2, 3, 7}) {
    for (std::size_t run = 0; run < 20; ++run) {
      int owners = 0;
      for (int worker = 0; worker < workers; ++worker)
        if (runs_on_worker(run, worker, workers)) {
          ++owners;
          EXPECT_EQ(static_cast<std::size_t>(worker), run % workers);
        }
      EXPECT_EQ(owners, 1) << "run " << run << " of " << workers << " workers";
    }
  }
}

TEST(CampaignGrid, RecordRoundTripsThroughJson) {
  CampaignGrid grid = small_grid();
  grid.run_arguments = {"--sigma", "0.1"};
  const CampaignGrid back = grid_from_json(nlohmann::json::parse(grid_json(grid).dump()));
  EXPECT_EQ(back.tasks, grid.tasks);
  EXPECT_EQ(back.algorithms, grid.algorithms);
  EXPECT_EQ(back.seeds, grid.seeds);
  EXPECT_EQ(back.budgets, grid.budgets);
  EXPECT_EQ(back.run_arguments, grid.run_arguments);
  expect_refused([] { grid_from_json(nlohmann::json{{"tasks", {"redarm"}}}); }, "");
  // A seed or budget that is not a whole number is refused, not cast (1e308
  // does not fit an integer at all).
  for (const char* field : {"seeds", "budgets"})
    for (const char* odd : {"1e308", "2.5", "\"3\""}) {
      nlohmann::json record = grid_json(grid);
      if (std::string(field) == "seeds")
        record["seeds"][0] = nlohmann::json::parse(odd);
      else
        record["budgets"]["redarm"] = nlohmann::json::parse(odd);
      expect_refused([&] { grid_from_json(record); }, std::string(field) + " must be whole numbers");
    }
}

TEST(CampaignGrid, ReconcileExtendsOnlyWhenAskedAndNeverChangesBudgetsOrRunFlags) {
  const CampaignGrid recorded = small_grid();
  EXPECT_EQ(expand(reconcile(recorded, recorded, false)).size(), 8u);

  CampaignGrid more = recorded;
  more.seeds = {1, 5};
  more.algorithms = {"serene"};
  expect_refused([&] { reconcile(recorded, more, false); }, "pass --extend");
  const CampaignGrid merged = reconcile(recorded, more, true);
  EXPECT_EQ(merged.seeds, (Seeds{3, 1, 5}));
  EXPECT_EQ(merged.algorithms, (Names{"ns", "rnd", "serene"}));
  EXPECT_EQ(merged.tasks, recorded.tasks);

  CampaignGrid new_task = recorded;
  new_task.tasks = {"hardmaze"};
  new_task.budgets = {{"hardmaze", 300}};
  EXPECT_EQ(reconcile(recorded, new_task, true).budgets.at("hardmaze"), 300);

  CampaignGrid other_budget = recorded;
  other_budget.budgets["redarm"] = 2000;
  expect_refused([&] { reconcile(recorded, other_budget, true); }, "budget of 1000");
  CampaignGrid other_flags = recorded;
  other_flags.run_arguments = {"--sigma", "0.2"};
  expect_refused([&] { reconcile(recorded, other_flags, true); }, "run flags");
}

TEST(RunCommand, EachFolderStateGetsTheConfigurationThatCompletesIt) {
  const TaskBinding task = make_task_binding("redarm");
  const RunSpec run{"redarm", "ns", 4, 3000};
  const RunResources resources{2, 500};
  const CampaignRun fresh = campaign_run(run, "D", RunFolderState::absent, resources, {"--sigma", "0.1"}, task);
  EXPECT_EQ(fresh.config.algorithm, "ns");
  EXPECT_EQ(fresh.config.budget, 3000);
  EXPECT_EQ(fresh.config.shared.seed, 4u);
  EXPECT_EQ(fresh.config.out, "D");
  EXPECT_EQ(fresh.config.threads, 2);
  EXPECT_TRUE(fresh.config.quiet);
  EXPECT_FALSE(fresh.config.overwrite);
  EXPECT_EQ(fresh.config.checkpoint_every, 500);
  EXPECT_EQ(fresh.config.episode_steps, task.default_episode_steps);
  EXPECT_TRUE(fresh.config.resume.empty());
  EXPECT_EQ(fresh.flags, (Names{"--sigma", "0.1"}));
  const CampaignRun again = campaign_run(run, "D", RunFolderState::partial, {1, 0}, {}, task);
  EXPECT_TRUE(again.config.overwrite);
  EXPECT_EQ(again.config.threads, 1);
  EXPECT_EQ(again.config.checkpoint_every, 0);
  // The checkpoint holds the run's own settings: only where and on how many threads.
  const CampaignRun resumed = campaign_run(run, "D", RunFolderState::resumable, resources, {"--sigma", "0.1"}, task);
  EXPECT_EQ(resumed.config.resume, "D");
  EXPECT_TRUE(resumed.config.out.empty());
  EXPECT_EQ(resumed.config.threads, 2);
  EXPECT_TRUE(resumed.config.quiet);
  EXPECT_TRUE(resumed.flags.empty());
}

TEST(RunFolder, StateFollowsTheFilesAndTemporariesAreCleared) {
  const fs::path dir = fs::temp_directory_path() / ("serene_run_folder_" + std::to_string(getpid()));
  fs::remove_all(dir);
  EXPECT_EQ(run_folder_state(dir.string()), RunFolderState::absent);
  fs::create_directories(dir);
  EXPECT_EQ(run_folder_state(dir.string()), RunFolderState::absent);
  std::ofstream(dir / "config.json") << "{}";
  std::ofstream(dir / "metrics.csv.tmp-123") << "half";
  EXPECT_EQ(run_folder_state(dir.string()), RunFolderState::partial);
  std::ofstream(dir / "checkpoint.bin") << "x";
  EXPECT_EQ(run_folder_state(dir.string()), RunFolderState::resumable);
  std::ofstream(dir / "summary.json") << "{}";
  EXPECT_EQ(run_folder_state(dir.string()), RunFolderState::complete);

  remove_leftover_temporaries(dir.string());
  std::set<std::string> left;
  for (const auto& entry : fs::directory_iterator(dir)) left.insert(entry.path().filename().string());
  EXPECT_EQ(left, (std::set<std::string>{"config.json", "checkpoint.bin", "summary.json"}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace serene
