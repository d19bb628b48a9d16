#pragma once
// SERENE (paper §4, Algorithms 1-3; docs/spec.md §4): a meta-scheduler that splits
// the budget in chunks of K evaluations, given in turn to exploration (the
// NoveltySearch class, unchanged) and to exploitation by emitters started
// from the rewarded policies NS met. With no reward ever found it is NS,
// draw for draw.
#include <functional>
#include <string>
#include <vector>

#include "algorithms/algorithm.hpp"
#include "algorithms/emitter.hpp"
#include "algorithms/novelty.hpp"
#include "algorithms/novelty_search.hpp"
#include "algorithms/serene_settings.hpp"

namespace serene {

// The budget's phases, in this order.
enum class SerenePhase : std::size_t { exploration, bootstrap, emitter };
std::vector<std::string> serene_phase_names();

// One phase as it ran: an exploration chunk, or the two steps of an
// exploitation chunk.
struct PhaseRecord {
  SerenePhase phase;
  long first_evaluation;
  long evaluations;
};

class Serene : public Algorithm {
 public:
  Serene(const AlgorithmSettings& shared, const SereneSettings& serene, std::size_t genome_size);
  // NS keeps a pointer to the reward archive.
  Serene(const Serene&) = delete;
  Serene& operator=(const Serene&) = delete;

  void run(EvaluationBudget& budget) override;
  std::vector<NamedArchive> archives() const override {
    return {{"novelty_archive", &ns_.archive()}, {"reward_archive", &reward_archive_}};
  }
  // "emitters": one row per emitter, in the order they were created.
  std::vector<NamedTable> tables() const override;
  std::vector<NamedValue> summary() const override;

  const NoveltySearch& novelty_search() const { return ns_; }
  const PolicySet& reward_archive() const { return reward_archive_; }
  const std::vector<PhaseRecord>& phases() const { return phases_; }
  // The emitter buffer: the emitters alive, running ones included (in an
  // emitter phase), in the order they were created.
  const std::vector<Emitter>& emitter_buffer() const { return emitters_; }
  // Every emitter, finished or alive, by id.
  std::vector<EmitterRecord> emitter_records() const;

 private:
  void explore(EvaluationBudget& budget);
  void exploit(EvaluationBudget& budget);
  // Both return the evaluations they spent.
  long bootstrap(EvaluationBudget& budget, long share);
  long run_emitters(EvaluationBudget& budget, long share);
  // One generation of every running emitter (`running`: their ids, in the
  // order they were picked), their children evaluated in one batch; the
  // emitters that stagnate are finished and leave `running`.
  void emitter_round(EvaluationBudget& budget, std::vector<long>& running,
                     const std::function<double(const double* bd)>& novelty);
  // A buffered emitter (not running), by the rule of docs/spec.md §4.
  std::size_t pick_emitter();
  std::size_t emitter_index(long id) const;
  // Rewarded policies of an exploration batch: the reward archive and the
  // candidates. `generation`: the NS policies that sigma_i is measured
  // against when taken at discovery.
  void collect_rewarded(const PolicySet& evaluated, const std::vector<const PolicySet*>& generation);
  void finish_emitter(std::size_t index);

  AlgorithmSettings shared_;
  SereneSettings serene_;
  EmitterSettings emitter_settings_;
  NoveltySearch ns_;
  PolicySet reward_archive_;
  // A rewarded policy met by NS, waiting to start an emitter.
  struct Candidate {
    std::size_t row;  // in the reward archive
    double sigma;     // sigma_i, if taken at discovery
  };
  std::vector<Candidate> candidates_;    // in the order they were met
  std::vector<Emitter> emitters_;        // the emitter buffer
  std::vector<EmitterRecord> finished_;  // discarded or terminated emitters
  std::vector<PhaseRecord> phases_;
  std::vector<double> reference_bds_;    // NS's reference set, frozen for one emitter step
  long next_emitter_id_ = 0;
  int reward_areas_ = 0;
  bool initialized_ = false;
};

}  // namespace serene
