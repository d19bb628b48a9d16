// serene_campaign: runs a grid of (task, algorithm, seed) at a given budget
// into one folder, skipping the runs already complete; interrupted, the same
// command resumes it. Started by an MPI launcher, every rank runs its share of
// the grid, each run whole on one rank.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <cstring>
#include <iostream>
#include <optional>

#include "algorithms/bindings/algorithm_binding.hpp"
#include "apps/campaign/campaign_folder.hpp"
#include "apps/campaign/campaign_grid.hpp"
#include "apps/campaign/campaign_runner.hpp"
#include "apps/campaign/campaign_tally.hpp"
#include "apps/campaign/run_command.hpp"
#include "cli/command_line.hpp"
#include "cli/error_line.hpp"
#include "cli/whole_number.hpp"
#include "experiment/mpi/rank_world.hpp"
#include "experiment/run/run_config.hpp"
#include "experiment/run/version.hpp"
#include "tasks/task_registry.hpp"

namespace {

constexpr const char* kProgram = "serene_campaign";

// What this process prints when a signal stops it; set before the handler.
std::string stop_line;

// Runs in flight cannot be stopped cleanly from here: the process ends at
// once. Every output file is written atomically, so a run folder holds either
// its previous version of a file or the new one, and the next invocation
// restarts (or resumes from its checkpoint) each run that did not finish.
extern "C" void stop_on_signal(int signal_number) {
  const ssize_t ignored = write(STDERR_FILENO, stop_line.data(), stop_line.size());
  (void)ignored;
  _exit(128 + signal_number);
}

// Over several ranks the launcher stops every rank with SIGTERM, whether the
// user interrupted it, a rank died or its node was cut off; rank 0 alone says
// so, in one line.
std::string stop_message(const serene::RankWorld& world) {
  if (!world.is_root()) return "";
  if (world.size() == 1) return "\n" + std::string(kProgram) + ": interrupted; run the same command again to resume\n";
  return "\n" + std::string(kProgram) +
         ": stopped by an interrupt, or by the MPI launcher because a rank died or its node could not be "
         "reached; run the same command again, on any number of ranks, to resume\n";
}

std::string joined(const std::vector<std::string>& names, const char* separator = ",") {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : separator) + name;
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace serene;
  RankWorld world(argc, argv);
  // Everything after "--" goes to every run unchanged.
  std::vector<std::string> run_flags;
  int own_argc = argc;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--") == 0) {
      run_flags.assign(argv + i + 1, argv + argc);
      own_argc = i;
      break;
    }

  std::string out, tasks_text = joined(built_task_names()), algorithms_text = joined(algorithm_names());
  std::string seeds_text = "1-5", budget_text, parallel = "runs";
  int threads = std::min(world.threads_per_rank(), kMaxThreads);
  long checkpoint_every = 0;
  bool extend = false;
  CLI::App app{std::string(kProgram) +
               ": run every (task, algorithm, seed) of a grid into DIR/<task>/<algo>/seed_<s>/, skipping the runs "
               "already complete. Flags after -- go to every run. Under mpirun or srun, each rank runs its share "
               "of the grid."};
  app.set_help_flag("-h,--help", "Print this help and exit");
  app.set_version_flag("--version", version_line(kProgram), "Print the version (and the build's git commit) and exit");
  app.add_option("--out", out, "Campaign folder DIR")->required();
  app.add_option("--tasks", tasks_text, "Tasks, comma-separated")->capture_default_str();
  app.add_option("--algos", algorithms_text, "Algorithms, comma-separated")->capture_default_str();
  app.add_option("--seeds", seeds_text, "Seeds: 1-5, 1,3,7 or a mix")->capture_default_str();
  app.add_option("--budget", budget_text,
                 "Evaluations per run: N, task=N,... or both (50000,antmaze=2000)")
      ->required();
  app.add_option("--parallel", parallel,
                 "runs: runs side by side, one thread each; evaluations: one run at a time on all threads")
      ->check(CLI::IsMember({"runs", "evaluations"}))
      ->capture_default_str();
  // The runs' own range: a run of --parallel evaluations takes them all.
  app.add_option("--threads", threads,
                 "Cores the campaign uses, per MPI rank (default: all cores, shared among the ranks of a node)")
      ->transform(whole_number_in(1, kMaxThreads))
      ->capture_default_str();
  app.add_option("--checkpoint-every", checkpoint_every, "Passed to every run: a checkpoint every N evaluations (0: none)")
      ->capture_default_str();
  app.add_flag("--extend", extend, "Allow adding tasks, algorithms or seeds to the grid recorded in DIR/campaign.json");

  // Every rank parses the same flags; rank 0 alone checks the grid against
  // campaign.json (and writes it) and prints. The other ranks take its verdict,
  // so that a bad command stops every rank with rank 0's one line, none
  // waiting for the others. The verdict is {"exit": code} or {"grid": ...}.
  const auto refuse = [&](const std::string& error) {
    if (world.is_root()) {
      std::cerr << error_line(kProgram, error) << '\n';
      world.error_line_printed();
    }
    return nlohmann::json{{"exit", 2}};
  };
  std::optional<CampaignLock> lock;  // rank 0's, held until the campaign ends
  const auto decide = [&]() -> nlohmann::json {
    try {
      app.name(argv[0]);
      parse_arguments(app, {argv + 1, argv + own_argc});
    } catch (const CLI::CallForHelp&) {
      if (world.is_root()) std::cout << app.help();
      return {{"exit", 0}};
    } catch (const CLI::CallForVersion& version) {
      if (world.is_root()) std::cout << version.what() << '\n';
      return {{"exit", 0}};
    } catch (const CLI::ParseError& error) {
      return refuse(error.what());
    }
    try {
      if (checkpoint_every < 0) throw std::invalid_argument("--checkpoint-every must not be negative");
      CampaignGrid grid;
      grid.tasks = parse_name_list("--tasks", tasks_text, built_task_names());
      grid.algorithms = parse_name_list("--algos", algorithms_text, algorithm_names());
      grid.seeds = parse_seeds(seeds_text);
      grid.budgets = parse_budgets(budget_text, grid.tasks, known_task_names());
      check_run_arguments(run_flags);
      for (const std::string& task : grid.tasks)
        grid.task_settings[task] = check_run_flags(make_task_binding(task), run_flags);
      grid.run_arguments = run_flags;
      if (world.is_root()) {
        OpenedCampaign opened = open_campaign_folder(out, grid, extend);
        lock.emplace(std::move(opened.lock));
        grid = opened.grid;
      }
      return {{"grid", grid_json(grid)}};
    } catch (const std::exception& error) {
      return refuse(error.what());
    }
  };
  const nlohmann::json verdict = nlohmann::json::parse(world.broadcast_from_root(decide().dump()));
  if (verdict.contains("exit")) return verdict["exit"].get<int>();
  const CampaignGrid grid = grid_from_json(verdict["grid"]);

  CampaignOptions options;
  options.out = out;
  options.mode = parallel == "runs" ? ParallelMode::runs : ParallelMode::evaluations;
  options.threads = threads;
  options.checkpoint_every = checkpoint_every;
  options.worker = world.rank();
  options.workers = world.size();

  stop_line = stop_message(world);
  std::signal(SIGINT, stop_on_signal);
  std::signal(SIGTERM, stop_on_signal);
  const CampaignTally tally = run_campaign(grid, options);

  // Every rank reports to rank 0, which prints the closing line for all: no
  // rank leaves before the others are done.
  const std::vector<std::string> reports = world.gather_at_root(tally_json(tally).dump());
  if (!world.is_root()) return tally.failed.empty() ? 0 : 1;
  std::vector<CampaignTally> tallies;
  for (const std::string& report : reports) tallies.push_back(tally_from_json(nlohmann::json::parse(report)));
  const CampaignTally total = sum_tallies(tallies);
  if (!total.failed.empty()) {
    std::cerr << error_line(kProgram, "failed: " + joined(total.failed, ", ") + " (" +
                                          describe_tally(total, world.size()) + "); their errors are above")
              << '\n';
    world.error_line_printed();
    return 1;
  }
  std::cout << kProgram << ": every run of " << out << " is complete (" << describe_tally(total, world.size()) << ")\n";
  return 0;
}
