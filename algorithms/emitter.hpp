#pragma once
// One SERENE emitter (paper §4, docs/spec.md §4): an elitist (M_E + m M_E)
// evolutionary algorithm on reward, started around a rewarded policy that NS
// met. Its life cycle is explicit: created from a candidate, bootstrapped for
// lambda generations, then kept in the emitter buffer (improvement > 0) or
// discarded; picked from the buffer to run, it either stagnates and is
// terminated, or goes back to the buffer when its phase's chunk is spent.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "algorithms/evaluation_budget.hpp"
#include "algorithms/policy_set.hpp"
#include "algorithms/serene_settings.hpp"
#include "engine/random.hpp"

namespace serene {

enum class EmitterStage { candidate, buffered, running, discarded, terminated };

struct EmitterSettings {
  int population = 6;                 // M_E
  int offspring_per_member = 2;       // m
  int bootstrap_generations = 6;      // lambda, the initial population included
  std::size_t stagnation_window = 0;  // B
  int novelty_samples = 5;            // N_Q: archived on termination
  ImprovementBaseline improvement_baseline = ImprovementBaseline::phase;
  EmitterSigmaScale sigma_scale = EmitterSigmaScale::per_gene;
};

// The emitter log's row of one emitter.
struct EmitterRecord {
  long id = 0;
  long ancestor_evaluation = 0;
  std::vector<double> ancestor_bd;  // bd_dims values
  double ancestor_reward = 0.0;
  int area = -1;
  double sigma = 0.0;
  double ancestor_novelty = 0.0;  // eta_i at the latest pick; 0 if never picked
  double bootstrap_improvement = 0.0;
  double improvement = 0.0;  // the latest one
  long generations = 0;
  long evaluations = 0;
  double best_reward = 0.0;
  long novelty_candidates = 0;  // members that were more novel than the ancestor
  EmitterStage stage = EmitterStage::candidate;
};

// "discarded_at_bootstrap", "terminated_stagnation" or "alive_at_end".
std::string emitter_ending(EmitterStage stage);

// What a bootstrap spends: M_E + (lambda - 1) m M_E evaluations.
long bootstrap_evaluations(const EmitterSettings& settings);

constexpr double kFallbackEmitterSigma = 0.05;

// sigma_i = min_j |theta_i - theta_j| / 3 (Euclidean, genome space) over the
// policies of `neighbours` other than the ancestor itself (told apart by its
// evaluation index); kFallbackEmitterSigma if that is 0 or there are none.
double initial_emitter_sigma(const double* ancestor, long ancestor_evaluation,
                             const std::vector<const PolicySet*>& neighbours);

class Emitter {
 public:
  // The ancestor theta_i is row `row` of `source`.
  Emitter(long id, const PolicySet& source, std::size_t row, double sigma, const EmitterSettings& settings);

  // candidate -> buffered if the improvement over the lambda generations is
  // > 0, else discarded. The budget must hold bootstrap_evaluations(). Its
  // policies join `reward_archive` as a step's children do (the released
  // code; the paper is silent), the initial population included.
  void bootstrap(Random& random, EvaluationBudget& budget, PolicySet& reward_archive);

  // At the start of an exploitation phase: a later improvement is taken
  // from the current generation on.
  void begin_phase();
  // buffered -> running, with eta_i the ancestor's novelty w.r.t. the NS
  // reference set of this phase (the released code takes it at every pick;
  // the paper does not say when).
  void pick(double ancestor_novelty);
  // One generation (running) in two halves, so that several emitters'
  // children can share one evaluated batch (--parallel-emitters). First
  // every member makes m children, at most `limit` of them, into
  // offspring()'s genomes; returns how many.
  std::size_t draw_children(Random& random, long limit);
  // Then, with `batch` holding them evaluated from row `first` on: the best
  // M_E of members and children by reward survive; children whose reward
  // beats the best so far join `reward_archive`; children more novel than
  // eta_i by `novelty` are candidates for the novelty archive.
  void absorb_children(Random& random, const PolicySet& batch, std::size_t first, PolicySet& reward_archive,
                       const std::function<double(const double* bd)>& novelty);
  bool stagnated() const;
  // running -> terminated; returns the N_Q novelty candidates for the
  // novelty archive (all of them if fewer).
  const PolicySet& terminate();
  // running -> buffered when the chunk is spent; the improvement is taken
  // again, from the generation of begin_phase() or from the emitter's first
  // generations (settings' improvement_baseline).
  void pause();

  long id() const { return record_.id; }
  EmitterStage stage() const { return record_.stage; }
  std::size_t ancestor_row() const { return ancestor_row_; }
  double improvement() const { return record_.improvement; }
  double best_reward() const { return record_.best_reward; }
  const PolicySet& population() const { return population_; }
  const PolicySet& offspring() const { return offspring_; }
  const EmitterRecord& record() const { return record_; }

 private:
  void expect(EmitterStage stage, const char* action) const;
  // Survivor selection after the children are evaluated, and the generation's records.
  void select_survivors();
  void record_generation(const PolicySet& evaluated);
  // The policies of `evaluated` whose reward beats the best so far join `reward_archive`.
  void archive_rewarded(const PolicySet& evaluated, PolicySet& reward_archive) const;
  // Keeps a uniform sample of N_Q of all the candidates offered (reservoir
  // sampling): the same law as drawing N_Q at termination, in bounded memory.
  void offer_novelty_candidate(Random& random, const PolicySet& from, std::size_t i);

  EmitterSettings settings_;
  EmitterRecord record_;
  double mutation_sigma_;  // per gene: sigma_i, or sigma_i / sqrt(n) (settings' sigma_scale)
  std::size_t ancestor_row_;
  PolicySet ancestor_;
  PolicySet population_;
  PolicySet offspring_;
  PolicySet novelty_sample_;
  std::vector<double> population_rewards_;  // mean reward of each generation's population
  std::vector<double> member_rewards_;      // each generation's population rewards, M_E a generation
  std::size_t phase_start_ = 0;             // first generation of the current phase
};

}  // namespace serene
