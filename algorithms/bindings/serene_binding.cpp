#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/bindings/named_option.hpp"
#include "algorithms/bindings/whole_number.hpp"
#include "algorithms/serene.hpp"
#include "algorithms/stagnation.hpp"

namespace serene {

namespace {

const NamedValues<NoveltyExclusion> kExclusions = {{"identity", NoveltyExclusion::identity},
                                                   {"nearest", NoveltyExclusion::nearest}};
const NamedValues<EmitterSigmaAt> kSigmaAt = {{"discovery", EmitterSigmaAt::discovery},
                                              {"bootstrap", EmitterSigmaAt::bootstrap}};
const NamedValues<EmitterSigmaScale> kSigmaScales = {{"per-gene", EmitterSigmaScale::per_gene},
                                                     {"distance", EmitterSigmaScale::distance}};
const NamedValues<BootstrapRule> kBootstrapRules = {{"paper", BootstrapRule::paper},
                                                    {"released", BootstrapRule::released}};
const NamedValues<ImprovementBaseline> kBaselines = {{"phase", ImprovementBaseline::phase},
                                                     {"birth", ImprovementBaseline::birth}};

}  // namespace

AlgorithmBinding serene_binding() {
  AlgorithmBinding binding;
  binding.name = "serene";
  binding.add_options = [](CLI::App& app, PluginSettings& own) {
    SereneSettings& serene = own.get<SereneSettings>();
    app.add_option("--chunk-size", serene.chunk, "SERENE: evaluations K of one exploration or exploitation phase")
        ->transform(whole_number_in(3L))
        ->capture_default_str();
    app.add_option("--emitter-pop-size", serene.emitter_population, "SERENE: emitter population M_E")
        ->transform(whole_number_in(1))
        ->capture_default_str();
    app.add_option("--bootstrap-generations", serene.bootstrap_generations,
                   "SERENE: generations lambda of an emitter's bootstrap, the initial population included")
        ->transform(whole_number_in(2))
        ->capture_default_str();
    app.add_option("--stagnation-window", serene.stagnation_window,
                   "SERENE: generations B of an emitter's stagnation window; 0: 120 + 20 n / M_E (n: genome size)")
        ->transform(whole_number_in<std::size_t>(0))
        ->capture_default_str();
    add_named_option(app, "--novelty-exclusion", serene.novelty_exclusion, kExclusions,
                     "SERENE: novelty of a point outside the reference set; identity: all its neighbours count "
                     "(docs/spec.md §3), nearest: the nearest one is dropped (the released code)");
    add_named_option(app, "--emitter-sigma-at", serene.emitter_sigma_at, kSigmaAt,
                     "SERENE: the NS generation an emitter's sigma_i is measured against; discovery: the one that "
                     "found its ancestor (the paper's formula, the released code), bootstrap: NS's when it is "
                     "bootstrapped");
    add_named_option(app, "--emitter-sigma-scale", serene.emitter_sigma_scale, kSigmaScales,
                     "SERENE: the std. dev. of an emitter's mutations; per-gene: sigma_i for each gene (the paper's "
                     "formula, the released code), distance: sigma_i / sqrt(n), so that a child's expected distance "
                     "from its parent is sigma_i");
    add_named_option(app, "--bootstrap-rule", serene.bootstrap_rule, kBootstrapRules,
                     "SERENE: bootstraps of a chunk; paper: while less than K/3 is spent on them, released: while "
                     "more than K/3 of the chunk is left");
    add_named_option(app, "--improvement-baseline", serene.improvement_baseline, kBaselines,
                     "SERENE: what an emitter's improvement is measured from; phase: its generation when the "
                     "exploitation phase began (the paper), birth: its first lambda/2 generations (the released "
                     "code)");
    app.add_option("--parallel-emitters", serene.parallel_emitters,
                   "SERENE: emitters N running side by side, their children evaluated as one batch of up to N x "
                   "m M_E (not the paper's schedule, which is N = 1; for many cores)")
        ->transform(whole_number_in<std::size_t>(1))
        ->capture_default_str();
  };
  binding.check = [](const PluginSettings& own) {
    const SereneSettings serene = own.value<SereneSettings>();
    if (serene.chunk < 3)
      throw std::invalid_argument("--chunk-size must be at least 3 (a third of it goes to the bootstrap)");
    if (serene.emitter_population < 1) throw std::invalid_argument("--emitter-pop-size must be at least 1");
    if (serene.bootstrap_generations < 2) throw std::invalid_argument("--bootstrap-generations must be at least 2");
    if (serene.parallel_emitters < 1) throw std::invalid_argument("--parallel-emitters must be at least 1");
    if (serene.stagnation_window != 0 && serene.stagnation_window < 2 * kStagnationEnds)
      throw std::invalid_argument("--stagnation-window must be 0 (the paper's formula) or at least " +
                                  std::to_string(2 * kStagnationEnds));
  };
  binding.describe = [](const PluginSettings& own, const ProblemInfo& problem, nlohmann::json& algorithm_settings) {
    const SereneSettings serene = own.value<SereneSettings>();
    algorithm_settings["serene"] = {
        {"chunk", serene.chunk},
        {"emitter_population", serene.emitter_population},
        {"bootstrap_generations", serene.bootstrap_generations},
        {"stagnation_window", serene.stagnation_window > 0
                                  ? serene.stagnation_window
                                  : stagnation_window(problem.genome_size, serene.emitter_population)},
        {"novelty_exclusion", name_of(kExclusions, serene.novelty_exclusion)},
        {"emitter_sigma_at", name_of(kSigmaAt, serene.emitter_sigma_at)},
        {"bootstrap_rule", name_of(kBootstrapRules, serene.bootstrap_rule)},
        {"improvement_baseline", name_of(kBaselines, serene.improvement_baseline)}};
    // Recorded only when it is not the paper's schedule, so that the files of a
    // run without the flag stay those of the builds before it.
    if (serene.parallel_emitters != 1) algorithm_settings["serene"]["parallel_emitters"] = serene.parallel_emitters;
    if (serene.emitter_sigma_scale != EmitterSigmaScale::per_gene)
      algorithm_settings["serene"]["emitter_sigma_scale"] = name_of(kSigmaScales, serene.emitter_sigma_scale);
  };
  binding.read = [](const nlohmann::json& algorithm_settings, PluginSettings& own) {
    const nlohmann::json& stored = algorithm_settings.at("serene");
    SereneSettings& serene = own.get<SereneSettings>();
    stored.at("chunk").get_to(serene.chunk);
    stored.at("emitter_population").get_to(serene.emitter_population);
    stored.at("bootstrap_generations").get_to(serene.bootstrap_generations);
    stored.at("stagnation_window").get_to(serene.stagnation_window);  // resolved: the same window
    serene.novelty_exclusion = value_named(kExclusions, stored.at("novelty_exclusion"), "novelty_exclusion");
    serene.emitter_sigma_at = value_named(kSigmaAt, stored.at("emitter_sigma_at"), "emitter_sigma_at");
    serene.bootstrap_rule = value_named(kBootstrapRules, stored.at("bootstrap_rule"), "bootstrap_rule");
    serene.improvement_baseline =
        value_named(kBaselines, stored.at("improvement_baseline"), "improvement_baseline");
    serene.parallel_emitters = stored.value("parallel_emitters", std::size_t{1});
    serene.emitter_sigma_scale =
        stored.contains("emitter_sigma_scale")
            ? value_named(kSigmaScales, stored.at("emitter_sigma_scale"), "emitter_sigma_scale")
            : EmitterSigmaScale::per_gene;
  };
  binding.make = [](const AlgorithmSettings& shared, const PluginSettings& own, std::size_t genome_size) {
    return std::unique_ptr<Algorithm>(new Serene(shared, own.value<SereneSettings>(), genome_size));
  };
  return binding;
}

}  // namespace serene
