#pragma once
// SERENE's own parameters (docs/spec.md §4, the paper's appendix); the NS and
// mutation parameters it shares with NS live in AlgorithmSettings.
#include <cstddef>

namespace serene {

// How the novelty of a point outside the reference set is taken. docs/spec.md §3
// excludes only a member, by identity; the released code dropped the nearest
// neighbour of every query. For members both rules agree.
enum class NoveltyExclusion { identity, nearest };

// Against which NS generation an emitter's sigma_i is measured (docs/spec.md
// §4): the one whose evaluation met its ancestor (the released code; the
// paper's formula names that generation's population and offspring), or the
// population and offspring of NS when the candidate is bootstrapped.
enum class EmitterSigmaAt { discovery, bootstrap };

// How an emitter's sigma_i becomes the standard deviation of its mutations
// (docs/spec.md §4): per gene, as the paper's formula and the released code
// apply it, so that a child lands about sqrt(n) sigma_i from its parent; or
// sigma_i / sqrt(n) per gene, so that the child's expected squared distance
// from its parent is sigma_i^2 (this project's reading of "at least 3 standard
// deviations away" in genome space).
enum class EmitterSigmaScale { per_gene, distance };

// How many bootstraps an exploitation chunk of K runs (docs/spec.md §4):
// while less than K/3 has been spent on them (the paper), or while more than
// K/3 of the chunk is left (the released code).
enum class BootstrapRule { paper, released };

// What an emitter's improvement is measured from when its chunk ends while it
// runs (docs/spec.md §4): the generation it had when the exploitation phase
// began (the paper), or its first lambda/2 generations (the released code).
enum class ImprovementBaseline { phase, birth };

// --parallel-emitters N, this project's option for clusters (docs/spec.md §4
// keeps the paper's schedule as N = 1): up to N emitters run side by side, one
// generation each per round, all their children evaluated as one batch.
struct SereneSettings {
  long chunk = 1000;                 // K: evaluations of one phase
  int emitter_population = 6;        // M_E
  int bootstrap_generations = 6;     // lambda, the initial population included
  std::size_t stagnation_window = 0; // B in generations; 0: 120 + 20 n / M_E
  NoveltyExclusion novelty_exclusion = NoveltyExclusion::identity;
  EmitterSigmaAt emitter_sigma_at = EmitterSigmaAt::discovery;
  EmitterSigmaScale emitter_sigma_scale = EmitterSigmaScale::per_gene;
  BootstrapRule bootstrap_rule = BootstrapRule::paper;
  ImprovementBaseline improvement_baseline = ImprovementBaseline::phase;
  std::size_t parallel_emitters = 1;  // N, see above
};

}  // namespace serene
