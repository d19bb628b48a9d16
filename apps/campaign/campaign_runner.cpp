#include "apps/campaign/campaign_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include "apps/campaign/campaign_folder.hpp"
#include "apps/campaign/run_command.hpp"
#include "apps/campaign/run_folder.hpp"
#include "apps/campaign/worker_share.hpp"
#include "cli/error_line.hpp"
#include "tasks/task_registry.hpp"

namespace serene {

namespace {

struct PendingRun {
  RunSpec spec;
  std::string folder;
  RunFolderState state;
};

// The progress lines, "[3/30] hardmaze ns seed 2: done in 41 s, coverage
// 0.71" ("[rank 1, 3/15] ..." over several ranks, counting the rank's share),
// each written whole in one write so that runs side by side, and ranks whose
// output the MPI launcher forwards, never mix them.
class ProgressReport {
 public:
  ProgressReport(std::size_t total, int worker, int workers)
      : total_(total), label_(workers > 1 ? "rank " + std::to_string(worker) + ", " : "") {}
  void line(const RunSpec& run, const std::string& what) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++finished_;
    const std::string text = "[" + label_ + std::to_string(finished_) + "/" + std::to_string(total_) + "] " +
                             run_name(run) + ": " + what + "\n";
    std::cout << text << std::flush;
  }

 private:
  std::mutex mutex_;
  std::size_t total_;
  std::string label_;
  std::size_t finished_ = 0;
};

double final_coverage(const std::string& folder) {
  std::ifstream in(folder + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  return summary.is_object() && summary.contains("coverage") ? summary["coverage"].get<double>() : -1.0;
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::string verb(RunFolderState state) {
  if (state == RunFolderState::resumable) return "resumed, done";
  if (state == RunFolderState::partial) return "restarted, done";
  return "done";
}

}  // namespace

CampaignTally run_campaign(const CampaignGrid& grid, const CampaignOptions& options) {
  const std::vector<RunSpec> runs = expand(grid);
  std::vector<RunSpec> share;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (runs_on_worker(i, options.worker, options.workers)) share.push_back(runs[i]);

  CampaignTally tally;
  tally.runs = share.size();
  ProgressReport report(share.size(), options.worker, options.workers);
  std::vector<PendingRun> pending;
  for (const RunSpec& run : share) {
    const std::string folder = run_folder_path(options.out, run);
    const RunFolderState state = run_folder_state(folder);
    if (state == RunFolderState::complete) {
      ++tally.skipped;
      report.line(run, "complete, skipped");
    } else {
      pending.push_back({run, folder, state});
    }
  }

  const bool side_by_side = options.mode == ParallelMode::runs;
  const int slots = side_by_side ? std::max(1, std::min<int>(options.threads, static_cast<int>(pending.size()))) : 1;
  const RunResources resources{side_by_side ? 1 : options.threads, options.checkpoint_every};
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex tally_mutex;
  const auto work = [&] {
    while (!failed) {
      const std::size_t index = next++;
      if (index >= pending.size()) return;
      const PendingRun& run = pending[index];
      const auto start = std::chrono::steady_clock::now();
      int code = 1;
      try {
        remove_leftover_temporaries(run.folder);
        const TaskBinding task = make_task_binding(run.spec.task);
        code = run_in_process(task, campaign_run(run.spec, run.folder, run.state, resources, grid.run_arguments, task));
      } catch (const std::exception& error) {  // the file system failing under the campaign
        std::cerr << error_line("serene_campaign", run_name(run.spec) + ": " + error.what()) + "\n" << std::flush;
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      {
        const std::lock_guard<std::mutex> lock(tally_mutex);
        if (code == 0)
          ++tally.done;
        else
          tally.failed.push_back(run_name(run.spec));
      }
      if (code != 0) {
        failed = true;
        report.line(run.spec, "failed (exit " + std::to_string(code) + "), see the error above; no new run starts");
        continue;
      }
      report.line(run.spec, verb(run.state) + " in " + format("%.1f", seconds) + " s, coverage " +
                                format("%.3f", final_coverage(run.folder)));
    }
  };
  std::vector<std::thread> threads;
  for (int slot = 1; slot < slots; ++slot) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();
  return tally;
}

}  // namespace serene
