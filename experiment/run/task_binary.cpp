#include "experiment/run/task_binary.hpp"

#include <iostream>
#include <optional>

#include "cli/command_line.hpp"
#include "cli/error_line.hpp"
#include "experiment/files/csv.hpp"
#include "experiment/output/output_dir.hpp"
#include "experiment/run/replay.hpp"
#include "experiment/run/resume.hpp"
#include "experiment/run/run_session.hpp"
#include "experiment/run/usage_error.hpp"
#include "experiment/run/version.hpp"

namespace serene {

namespace {

// A replay given a flag only a search reads would silently ignore it.
void refuse_search_flags(const CLI::App& app) {
  std::string given;
  for (const std::string& flag : given_search_flags(app)) given += (given.empty() ? "" : ", ") + flag;
  if (!given.empty()) throw UsageError("--eval replays the genomes as given; only a search reads " + given);
}

int replay(const RunConfig& config, const TaskBinding& task, BatchEvaluator& evaluator) {
  const std::string out = as_usage_error([&] { return check_output_file(config.out, config.overwrite); });
  std::size_t replayed = 0;
  try {
    replayed = replay_genome_file(config.eval, evaluator, out);
  } catch (const BadInputFile& error) {
    throw UsageError(error.what());
  }
  if (!config.quiet)
    std::cout << "serene_" << task.name << ": replayed " << replayed << " genomes into " << config.out << '\n';
  return 0;
}

}  // namespace

int run_task_binary(int argc, char** argv, const TaskBinding& task) {
  RankWorld world(argc, argv);
  return run_task(task, default_run_config(task, world), std::vector<std::string>(argv, argv + argc), world);
}

int run_task(const TaskBinding& task, RunConfig config, const std::vector<std::string>& command_line,
             const RankWorld& world) {
  const std::string program = "serene_" + task.name;
  // Only rank 0 prints and writes; every way out of it releases the workers.
  // Every rank parses the same flags, so a worker usually fails its setup
  // just as rank 0 does; it then answers rank 0's batches with its error.
  const auto finish = [&](int code, const std::string& error) {
    if (!world.is_root()) {
      world.serve(nullptr, error);
      return 0;
    }
    if (!error.empty()) {
      std::cerr << error_line(program, error) << '\n';
      world.error_line_printed();
    }
    world.stop_workers();
    return code;
  };

  CLI::App app{program + ": run a search algorithm on the " + task.name +
               " task, or replay genomes (--eval)."};
  app.set_help_flag("-h,--help", "Print this help and exit");
  app.set_version_flag("--version", version_line(program), "Print the version (and the build's git commit) and exit");
  add_run_options(app, config, task);
  try {
    app.name(command_line.front());
    parse_arguments(app, {command_line.begin() + 1, command_line.end()});
    if (config.out.empty() && config.resume.empty()) throw CLI::RequiredError("--out");
  } catch (const CLI::CallForHelp&) {
    if (world.is_root()) std::cout << app.help();
    return finish(0, "");
  } catch (const CLI::CallForVersion& version) {
    if (world.is_root()) std::cout << version.what() << '\n';
    return finish(0, "");
  } catch (const CLI::ParseError& error) {
    return finish(2, error.what());
  }

  try {
    std::optional<Checkpoint> resumed;
    if (!config.resume.empty()) resumed = prepare_resume(app, config, task, command_line);
    if (!config.eval.empty()) refuse_search_flags(app);
    as_usage_error([&] { check_run_config(config); });
    const std::unique_ptr<BatchEvaluator> evaluator = as_usage_error([&] {
      const TaskRuntime runtime{config.threads, config.episode_steps, config.shared.seed, config.math};
      return task.make_evaluator(runtime, config.own);
    });
    if (evaluator->problem().bd_dims() != task.bd_dims)
      throw std::logic_error("serene_" + task.name + ": the task's binding and its evaluator disagree on bd_dims");
    if (!world.is_root()) {
      world.serve(evaluator.get(), "");
      return 0;
    }
    const std::unique_ptr<BatchEvaluator> spread = world.spread(*evaluator);
    BatchEvaluator& batches = spread ? *spread : *evaluator;
    return finish(config.eval.empty() ? run_session(config, task, batches, std::move(resumed))
                                      : replay(config, task, batches),
                  "");
  } catch (const UsageError& error) {
    return finish(2, error.what());
  } catch (const std::exception& error) {
    return finish(1, error.what());
  }
}

}  // namespace serene
