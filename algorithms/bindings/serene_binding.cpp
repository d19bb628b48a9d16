#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/bindings/setting_kinds.hpp"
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

SettingsSchema<PluginSettings> serene_settings() {
  using S = SereneSettings;
  return {
      whole_setting({"--chunk-size", "serene", "chunk",
                     "SERENE: evaluations K of one exploration or exploitation phase (a third of it goes to the "
                     "bootstrap)",
                     "K"},
                    in_plugin(&S::chunk), 3L),
      whole_setting({"--emitter-pop-size", "serene", "emitter_population", "SERENE: emitter population M_E", "M_E"},
                    in_plugin(&S::emitter_population), 1),
      whole_setting({"--bootstrap-generations", "serene", "bootstrap_generations",
                     "SERENE: generations lambda of an emitter's bootstrap, the initial population included", "λ"},
                    in_plugin(&S::bootstrap_generations), 2),
      whole_setting({"--stagnation-window", "serene", "stagnation_window",
                     "SERENE: generations B of an emitter's stagnation window; 0: 120 + 20 n / M_E (n: genome size); "
                     "otherwise at least " +
                         std::to_string(2 * kStagnationEnds) + " (config.json records the window resolved)",
                     "B"},
                    in_plugin(&S::stagnation_window), std::size_t{0}),
      choice_setting({"--novelty-exclusion", "serene", "novelty_exclusion",
                      "SERENE: novelty of a point outside the reference set; identity: all its neighbours count "
                      "(docs/spec.md §3), nearest: the nearest one is dropped (the released code)", ""},
                     in_plugin(&S::novelty_exclusion), kExclusions),
      choice_setting({"--emitter-sigma-at", "serene", "emitter_sigma_at",
                      "SERENE: the NS generation an emitter's sigma_i is measured against; discovery: the one that "
                      "found its ancestor (the paper's formula, the released code), bootstrap: NS's when it is "
                      "bootstrapped", ""},
                     in_plugin(&S::emitter_sigma_at), kSigmaAt),
      recorded_only_when_set(choice_setting({"--emitter-sigma-scale", "serene", "emitter_sigma_scale",
                      "SERENE: the std. dev. of an emitter's mutations; per-gene: sigma_i for each gene (the paper's "
                      "formula, the released code), distance: sigma_i / sqrt(n), so that a child's expected distance "
                      "from its parent is sigma_i", ""},
                     in_plugin(&S::emitter_sigma_scale), kSigmaScales)),
      choice_setting({"--bootstrap-rule", "serene", "bootstrap_rule",
                      "SERENE: bootstraps of a chunk; paper: while less than K/3 is spent on them, released: while "
                      "more than K/3 of the chunk is left", ""},
                     in_plugin(&S::bootstrap_rule), kBootstrapRules),
      choice_setting({"--improvement-baseline", "serene", "improvement_baseline",
                      "SERENE: what an emitter's improvement is measured from; phase: its generation when the "
                      "exploitation phase began (the paper), birth: its first lambda/2 generations (the released "
                      "code)", ""},
                     in_plugin(&S::improvement_baseline), kBaselines),
      recorded_only_when_set(whole_setting({"--parallel-emitters", "serene", "parallel_emitters",
                     "SERENE: emitters N running side by side, their children evaluated as one batch of up to N x "
                     "m M_E (not the paper's schedule, which is N = 1; for many cores)", "N"},
                    in_plugin(&S::parallel_emitters), std::size_t{1})),
  };
}

}  // namespace

AlgorithmBinding serene_binding() {
  AlgorithmBinding binding;
  binding.name = "serene";
  binding.settings = serene_settings();
  binding.check = [](const PluginSettings& own) {
    const SereneSettings serene = own.value<SereneSettings>();
    if (serene.stagnation_window != 0 && serene.stagnation_window < 2 * kStagnationEnds)
      throw std::invalid_argument("--stagnation-window must be 0 (the paper's formula) or at least " +
                                  std::to_string(2 * kStagnationEnds));
  };
  binding.resolve = [](const PluginSettings& own, const ProblemInfo& problem, nlohmann::json& algorithm_settings) {
    const SereneSettings serene = own.value<SereneSettings>();
    // The window the run uses, so that --resume and a reader need not know the formula.
    if (serene.stagnation_window == 0)
      algorithm_settings["serene"]["stagnation_window"] =
          stagnation_window(problem.genome_size, serene.emitter_population);
  };
  binding.make = [](const AlgorithmSettings& shared, const PluginSettings& own, std::size_t genome_size) {
    return std::unique_ptr<Algorithm>(new Serene(shared, own.value<SereneSettings>(), genome_size));
  };
  return binding;
}

}  // namespace serene
