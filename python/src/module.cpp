// serene._core: the tasks and algorithms of the project for the Python
// package serene (python/serene), which gives them their public names
// (docs/python.md). Settings are read by each binding's own flags
// (keyword_settings.hpp); arrays cross the seam in array_seam.cpp.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <mutex>

#include "algorithms/bindings/algorithm_binding.hpp"
#include "experiment/metrics/progress.hpp"
#include "experiment/output/run_files.hpp"
#include "experiment/run/run_config.hpp"
#include "experiment/run/version.hpp"
#include "python/src/array_seam.hpp"
#include "python/src/ask_tell_run.hpp"
#include "python/src/kept_run.hpp"
#include "python/src/keyword_settings.hpp"
#include "python/src/settings_reference.hpp"
#include "tasks/task_registry.hpp"

namespace serene {

namespace {

// Python keyword settings as flag text: whole numbers as such, reals in hex
// (exact), names as given; with their Python types for the check.
std::vector<GivenSetting> given_settings(const py::dict& settings) {
  const py::module_ numbers = py::module_::import("numbers"), builtins = py::module_::import("builtins");
  std::vector<GivenSetting> given;
  for (const auto& [key, value] : settings) {
    GivenSetting setting;
    setting.keyword = py::str(key);
    std::string repr = py::repr(value);
    if (repr.size() > 40) repr = repr.substr(0, 37) + "...";
    setting.description = py::str(py::type::of(value).attr("__name__")).cast<std::string>() + " " + repr;
    if (py::isinstance<py::bool_>(value)) {
      setting.type = GivenType::other;
    } else if (py::isinstance(value, numbers.attr("Integral"))) {
      setting.type = GivenType::whole;
      setting.text = py::str(builtins.attr("int")(value));
    } else if (py::isinstance(value, numbers.attr("Real"))) {
      setting.type = GivenType::real;
      setting.text = py::str(builtins.attr("float")(value).attr("hex")());
    } else if (py::isinstance<py::str>(value)) {
      setting.type = GivenType::text;
      setting.text = value.cast<std::string>();
    }
    given.push_back(setting);
  }
  return given;
}

// Parses keyword settings; a value of the wrong type is Python's TypeError.
void parse_keywords(CLI::App& app, const std::vector<SettingInfo>& accepted, const py::dict& settings,
                    const std::string& owner) {
  try {
    parse_keyword_settings(app, accepted, given_settings(settings), owner);
  } catch (const SettingTypeError& error) {
    throw py::type_error(error.what());
  }
}

// Checks for Ctrl-C while ask() or tell() waits: KeyboardInterrupt.
void check_signals() {
  const py::gil_scoped_acquire acquire;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

py::tuple problem_tuple(const ProblemInfo& problem) {
  return py::make_tuple(problem.genome_size, bd_bounds_of(problem), problem.reward_areas);
}

// A task's evaluator, one per thread count asked for (the results do not
// depend on it); evaluations run one at a time, without the GIL.
class PythonTask {
 public:
  // episode_steps 0: the task's default; math: "exact" or "fast" (--math).
  PythonTask(const std::string& name, int threads, int episode_steps, std::uint64_t seed, const std::string& math,
             const py::dict& settings)
      : binding_(make_task_binding(name)) {
    CLI::App app;
    add_setting_options(app, binding_.settings, own_);
    parse_keywords(app, infos_of(binding_.settings), settings, name);
    runtime_ = TaskRuntime{threads, episode_steps > 0 ? episode_steps : binding_.default_episode_steps, seed,
                           value_named(kMathModes, math, "math")};
    default_ = &evaluator(threads);
  }

  py::tuple problem() const { return problem_tuple(default_->problem()); }
  std::vector<std::string> state_columns() const { return default_->final_state_columns(); }
  std::string settings_json() const { return describe_task_settings(binding_, own_).dump(); }

  py::dict evaluate(const py::handle& genomes, int threads) {
    const GenomeMatrix matrix = genomes_from_array(genomes, default_->problem().genome_size);
    Evaluations outcomes;
    outcomes.resize(0, default_->final_state_columns().size());
    {
      const py::gil_scoped_release release;
      const std::lock_guard<std::mutex> lock(mutex_);
      if (matrix.rows() > 0) evaluator(threads).evaluate(matrix, outcomes);
    }
    return evaluations_to_arrays(outcomes, default_->final_state_columns());
  }

 private:
  TaskBinding binding_;
  PluginSettings own_;
  TaskRuntime runtime_;
  std::mutex mutex_;
  std::map<int, std::unique_ptr<BatchEvaluator>> evaluators_;
  BatchEvaluator* default_ = nullptr;

  BatchEvaluator& evaluator(int threads) {
    if (threads < 1 || threads > kMaxThreads)
      throw std::invalid_argument("threads must be in 1.." + std::to_string(kMaxThreads) + " (got " +
                                  std::to_string(threads) + ")");
    std::unique_ptr<BatchEvaluator>& slot = evaluators_[threads];
    if (!slot) {
      TaskRuntime runtime = runtime_;
      runtime.threads = threads;
      try {
        slot = binding_.make_evaluator(runtime, own_);
      } catch (const std::runtime_error& error) {  // a map or model that cannot be read: a bad setting
        evaluators_.erase(threads);
        throw std::invalid_argument(binding_.name + ": " + error.what());
      }
    }
    return *slot;
  }
};

// An algorithm's ask/tell run, with its settings read as the binaries' flags.
class PythonRun {
 public:
  PythonRun(const std::string& algorithm, long genome_size,
            const BdBounds& bd_bounds, int reward_areas, std::uint64_t seed, long budget, long metrics_every,
            const py::dict& settings) {
    const AlgorithmBinding& binding = find_algorithm(algorithm);
    const ProblemInfo problem = problem_from_python(genome_size, bd_bounds, reward_areas);
    AlgorithmSettings shared = settings_with_seed(seed);
    PluginSettings own;
    CLI::App app;
    add_shared_options(app, shared);
    add_setting_options(app, binding.settings, own);
    std::vector<SettingInfo> accepted = infos_of(shared_settings_schema());
    for (const SettingInfo& info : infos_of(binding.settings)) accepted.push_back(info);
    parse_keywords(app, accepted, settings, algorithm);
    check_shared_settings(shared);
    check_algorithm_settings(binding, own);
    if (metrics_every < 1) throw py::value_error("metrics_every must be at least 1");
    nlohmann::json described = {{"seed", seed}, {"budget", budget}};
    write_settings(shared_settings_schema(), shared, described);
    describe_algorithm_settings(binding, own, problem, described);
    settings_json_ = described.dump();
    record_ = {{"algorithm", algorithm},
               {"budget", budget},
               {"seed", seed},
               {"metrics_every", metrics_every},
               {"algorithm_settings", algorithm_settings_json(algorithm, shared, own, problem)},
               {"problem", problem_json(problem)}};
    record_build(record_);
    run_ = std::make_unique<AskTellRun>(binding.make(shared, own, problem.genome_size), problem, budget, metrics_every);
  }

  // What this run knows of its config.json; the package adds the task and
  // the keywords it rebuilds the run from (python/serene/algorithms.py).
  std::string record() const { return record_.dump(); }

  // Runs you keep (python/src/kept_run.hpp).
  void save(const std::string& folder, const std::string& config, bool overwrite) const {
    save_run_folder(*run_, folder, nlohmann::json::parse(config), overwrite);
  }
  py::bytes checkpoint(const std::string& config) const {
    return py::bytes(encode_run_checkpoint(*run_, nlohmann::json::parse(config)));
  }
  void resume(const py::bytes& checkpoint, const std::string& config) {
    const std::string bytes = checkpoint;
    const py::gil_scoped_release release;
    resume_saved_run(*run_, bytes, nlohmann::json::parse(config), record_, check_signals);
  }

  py::object ask() {
    const GenomeMatrix* batch = nullptr;
    {
      const py::gil_scoped_release release;
      batch = run_->ask(check_signals);
    }
    return batch ? py::object(genomes_to_array(*batch)) : py::object(py::none());
  }

  void tell(const py::handle& bd, const py::handle& reward, const py::handle& area) {
    Evaluations outcomes = evaluations_from_arrays(bd, reward, area, run_->problem());
    const py::gil_scoped_release release;
    run_->tell(std::move(outcomes), check_signals);
  }

  bool done() const { return run_->done(); }
  long evaluations() const { return run_->evaluations(); }
  long budget() const { return run_->budget(); }
  py::tuple problem() const { return problem_tuple(run_->problem()); }
  const std::string& settings_json() const { return settings_json_; }

  py::dict archives() const {
    py::dict archives;
    for (const NamedArchive& archive : run_->algorithm().archives())
      archives[py::str(archive.name)] = policies_to_arrays(*archive.policies);
    return archives;
  }

  MetricsRow metrics_row() const { return run_->metrics().row(); }

  // The metrics as of now, and the rows so far as metrics.csv has them.
  py::dict metrics() const {
    const MetricsLog& log = run_->metrics();
    const MetricsRow row = log.row();
    py::dict phases;
    for (std::size_t p = 0; p < log.phase_names().size(); ++p)
      phases[py::str(log.phase_names()[p])] = row.evals_phase[p];
    py::dict metrics;
    metrics["evaluations"] = row.evaluations;
    metrics["coverage"] = row.coverage;
    metrics["coverage_exploration"] = row.coverage_exploration;
    metrics["uniformity"] = row.uniformity;
    metrics["max_reward"] = row.max_reward;
    metrics["max_reward_archive"] = row.max_reward_archive;
    metrics["qd_score"] = row.qd_score;
    metrics["evals_exploration"] = row.evals_exploration;
    metrics["evals_area"] = row.evals_area;
    metrics["evals_phase"] = phases;
    return metrics;
  }
  std::string metrics_csv_text() const {
    const MetricsLog& log = run_->metrics();
    return metrics_csv(log.rows(), run_->problem().reward_areas, log.phase_names());
  }
  // The algorithm's own tables (SERENE's emitters) as their CSV files have them.
  py::dict tables_csv_text() const {
    py::dict tables;
    for (const NamedTable& table : run_->algorithm().tables()) tables[py::str(table.name)] = table_csv(table);
    return tables;
  }
  py::dict summary() const {
    py::dict values;
    for (const NamedValue& value : run_->algorithm().summary()) values[py::str(value.name)] = value.value;
    return values;
  }

 private:
  std::unique_ptr<AskTellRun> run_;
  std::string settings_json_;
  nlohmann::json record_;
};

// The binaries' progress line, for Algorithm.run(progress=...): written
// through `write` (sys.stderr, so that a notebook shows it too).
class PythonProgressLine {
 public:
  PythonProgressLine(const std::string& label, double every_seconds, bool terminal, const py::function& write)
      : line_(label, true, every_seconds, terminal, [write](const std::string& text) { write(text); }) {}
  void update(const PythonRun& run) {
    line_.update(run.evaluations(), run.budget(), [&] { return run.metrics_row(); });
  }
  void finish() { line_.finish(); }

 private:
  ProgressLine line_;
};

}  // namespace

}  // namespace serene

PYBIND11_MODULE(_core, module) {
  using namespace serene;
  module.doc() = "The compiled core of the serene package; use serene.tasks and serene.algorithms.";
  module.def("task_names", &built_task_names, "Tasks built into this module (the ant maze needs MuJoCo).");
  module.def("algorithm_names", &algorithm_names, "Algorithms by their --algo names.");
  module.def("settings_reference", &settings_reference,
             "Every algorithm's and built task's settings: flag, keyword, type, range or choices, default, help.");
  module.attr("default_budget") = RunConfig().budget;
  module.attr("default_metrics_every") = RunConfig().metrics_every;
  module.attr("default_seed") = RunConfig().shared.seed;
  module.attr("max_threads") = kMaxThreads;
  module.attr("version") = project_version();
  module.attr("commit") = build_commit();

  py::class_<PythonTask>(module, "Task")
      .def(py::init<const std::string&, int, int, std::uint64_t, const std::string&, const py::dict&>(),
           py::arg("name"), py::arg("threads"), py::arg("episode_steps"), py::arg("seed"), py::arg("math"),
           py::arg("settings"))
      .def_property_readonly("problem", &PythonTask::problem)
      .def_property_readonly("state_columns", &PythonTask::state_columns)
      .def_property_readonly("settings_json", &PythonTask::settings_json)
      .def("evaluate", &PythonTask::evaluate, py::arg("genomes"), py::arg("threads"));

  py::class_<PythonRun>(module, "Run")
      .def(py::init<const std::string&, long, const BdBounds&, int, std::uint64_t, long, long, const py::dict&>(),
           py::arg("algorithm"), py::arg("genome_size"), py::arg("bd_bounds"),
           py::arg("reward_areas"), py::arg("seed"), py::arg("budget"), py::arg("metrics_every"), py::arg("settings"))
      .def("ask", &PythonRun::ask)
      .def("tell", &PythonRun::tell, py::arg("bd"), py::arg("reward"), py::arg("area"))
      .def_property_readonly("done", &PythonRun::done)
      .def_property_readonly("evaluations", &PythonRun::evaluations)
      .def_property_readonly("budget", &PythonRun::budget)
      .def_property_readonly("problem", &PythonRun::problem)
      .def_property_readonly("settings_json", &PythonRun::settings_json)
      .def_property_readonly("record", &PythonRun::record)
      .def("save", &PythonRun::save, py::arg("folder"), py::arg("config"), py::arg("overwrite"))
      .def("checkpoint", &PythonRun::checkpoint, py::arg("config"))
      .def("resume", &PythonRun::resume, py::arg("checkpoint"), py::arg("config"))
      .def("archives", &PythonRun::archives)
      .def("metrics", &PythonRun::metrics)
      .def("metrics_csv", &PythonRun::metrics_csv_text)
      .def("tables_csv", &PythonRun::tables_csv_text)
      .def("summary", &PythonRun::summary);

  py::class_<PythonProgressLine>(module, "ProgressLine")
      .def(py::init<const std::string&, double, bool, const py::function&>(), py::arg("label"),
           py::arg("every_seconds"), py::arg("terminal"), py::arg("write"))
      .def("update", &PythonProgressLine::update, py::arg("run"))
      .def("finish", &PythonProgressLine::finish);
}
