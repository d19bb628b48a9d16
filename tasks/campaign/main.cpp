// serene_campaign: runs a grid of (task, algorithm, seed) at a given budget
// into one folder, skipping the runs already complete; interrupted, the same
// command resumes it.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstring>
#include <iostream>

#include "algorithms/registry.hpp"
#include "engine/parallel.hpp"
#include "tasks/campaign/campaign_folder.hpp"
#include "tasks/campaign/campaign_grid.hpp"
#include "tasks/campaign/campaign_runner.hpp"
#include "tasks/campaign/task_registry.hpp"

namespace {

constexpr const char* kProgram = "serene_campaign";

// Runs in flight cannot be stopped cleanly from here: the process ends at
// once. Every output file is written atomically, so a run folder holds either
// its previous version of a file or the new one, and the next invocation
// restarts (or resumes from its checkpoint) each run that did not finish.
extern "C" void stop_on_signal(int signal_number) {
  const char message[] = "\nserene_campaign: interrupted; run the same command again to resume\n";
  const ssize_t ignored = write(STDERR_FILENO, message, sizeof message - 1);
  (void)ignored;
  _exit(128 + signal_number);
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ",") + name;
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace serene;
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
  int threads = available_cores();
  long checkpoint_every = 0;
  bool extend = false;
  CLI::App app{std::string(kProgram) +
               ": run every (task, algorithm, seed) of a grid into DIR/<task>/<algo>/seed_<s>/, skipping the runs "
               "already complete. Flags after -- go to every run."};
  app.set_help_flag("-h,--help", "Print this help and exit");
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
  app.add_option("--threads", threads, "Cores the campaign uses (default: all)")->capture_default_str();
  app.add_option("--checkpoint-every", checkpoint_every, "Passed to every run: a checkpoint every N evaluations (0: none)")
      ->capture_default_str();
  app.add_flag("--extend", extend, "Allow adding tasks, algorithms or seeds to the grid recorded in DIR/campaign.json");

  try {
    app.parse(own_argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& error) {
    std::cerr << kProgram << ": error: " << error.what() << '\n';
    return 2;
  }

  CampaignGrid grid;
  CampaignOptions options;
  try {
    if (threads < 1) throw std::invalid_argument("--threads must be at least 1");
    if (checkpoint_every < 0) throw std::invalid_argument("--checkpoint-every must not be negative");
    grid.tasks = parse_name_list("--tasks", tasks_text, built_task_names());
    grid.algorithms = parse_name_list("--algos", algorithms_text, algorithm_names());
    grid.seeds = parse_seeds(seeds_text);
    grid.budgets = parse_budgets(budget_text, grid.tasks, known_task_names());
    check_run_arguments(run_flags);
    grid.run_arguments = run_flags;
    grid = open_campaign_folder(out, grid, extend);
  } catch (const std::exception& error) {
    std::cerr << kProgram << ": error: " << error.what() << '\n';
    return 2;
  }
  options.out = out;
  options.mode = parallel == "runs" ? ParallelMode::runs : ParallelMode::evaluations;
  options.threads = threads;
  options.checkpoint_every = checkpoint_every;

  std::signal(SIGINT, stop_on_signal);
  std::signal(SIGTERM, stop_on_signal);
  int code = 1;
  try {
    code = run_campaign(grid, options);
  } catch (const std::exception& error) {  // the file system failing under the campaign
    std::cerr << kProgram << ": error: " << error.what() << '\n';
    return 1;
  }
  if (code == 0) std::cout << kProgram << ": every run of " << out << " is complete\n";
  return code;
}
