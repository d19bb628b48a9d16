// --parallel-emitters N (docs/spec.md §4): up to N emitters run side by
// side, and one round of theirs is one batch holding each one's children in
// the order they were picked.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "algorithms/serene.hpp"
#include "support/recording_task.hpp"
#include "support/toy_task.hpp"

namespace serene {
namespace {

using serene::testing::RecordingTask;
using serene::testing::ToyTask;

constexpr std::size_t kGenes = 4;
constexpr std::size_t kChildren = 12;  // M_E 6 x m 2

// One batch evaluated while emitters ran: the batch's genomes and, for each
// running emitter, its id and the children it drew.
struct EmitterRound {
  long first_evaluation;
  std::vector<double> batch;
  std::size_t alive;  // emitters in the buffer
  std::vector<std::pair<long, std::vector<double>>> drawn;
};

class RoundWatch : public BudgetObserver {
 public:
  RoundWatch(const Serene& serene, const RecordingTask& task) : serene_(serene), task_(task) {}
  void batch_evaluated(long used, long /*budget*/) override {
    const std::size_t rows = task_.batch_sizes.back();
    EmitterRound round{used - static_cast<long>(rows),
                       std::vector<double>(task_.genomes.end() - static_cast<long>(rows * kGenes), task_.genomes.end()),
                       serene_.emitter_buffer().size(),
                       {}};
    for (const Emitter& emitter : serene_.emitter_buffer())
      if (emitter.stage() == EmitterStage::running) {
        const GenomeMatrix& children = emitter.offspring().genomes;
        round.drawn.push_back({emitter.id(), {children.data(), children.data() + children.rows() * kGenes}});
      }
    if (!round.drawn.empty()) rounds.push_back(std::move(round));
  }
  std::vector<EmitterRound> rounds;

 private:
  const Serene& serene_;
  const RecordingTask& task_;
};

struct WatchedRun {
  std::vector<EmitterRound> rounds;
  std::vector<EmitterRecord> emitters;
};

// A small reward area at the edge, which seed 4 reaches after a few
// exploration chunks and where at most 3 emitters live at a time; and a wide
// one, where dozens do. The shortest stagnation window (40 generations) makes
// emitters stop, and others take their slots, within a phase.
const std::vector<RewardArea> kEdgeArea = {{0.93, 0.5, 0.03}};
const std::vector<RewardArea> kWideArea = {{0.8, 0.5, 0.15}};

WatchedRun watched_run(std::size_t parallel, long total, const std::vector<RewardArea>& areas) {
  ToyTask toy(kGenes, areas);
  RecordingTask task(toy);
  EvaluationBudget budget(task, total);
  SereneSettings settings;
  settings.parallel_emitters = parallel;
  settings.stagnation_window = 40;
  Serene serene(settings_with_seed(4), settings, kGenes);
  RoundWatch watch(serene, task);
  budget.add_observer(watch);
  serene.run(budget);
  return {watch.rounds, serene.emitter_records()};
}

// The emitters of a round in batch order: the one whose children open the
// batch, then the next, ...; those that drew none (the budget's cut) last.
std::vector<long> batch_order(const EmitterRound& round) {
  std::vector<long> order, idle;
  std::size_t offset = 0;
  std::vector<bool> placed(round.drawn.size(), false);
  for (std::size_t e = 0; e < round.drawn.size(); ++e)
    if (round.drawn[e].second.empty()) {
      placed[e] = true;
      idle.push_back(round.drawn[e].first);
    }
  while (offset < round.batch.size()) {
    bool found = false;
    for (std::size_t e = 0; e < round.drawn.size() && !found; ++e) {
      const std::vector<double>& children = round.drawn[e].second;
      if (placed[e] || offset + children.size() > round.batch.size() ||
          !std::equal(children.begin(), children.end(), round.batch.begin() + static_cast<long>(offset)))
        continue;
      placed[e] = found = true;
      order.push_back(round.drawn[e].first);
      offset += children.size();
    }
    if (!found) return {};  // children no running emitter drew
  }
  if (std::find(placed.begin(), placed.end(), false) != placed.end()) return {};  // drawn but not evaluated
  order.insert(order.end(), idle.begin(), idle.end());
  return order;
}

// Whether `round` follows the round before it in the same emitter phase.
bool follows(const std::vector<EmitterRound>& rounds, std::size_t r) {
  return r > 0 && rounds[r - 1].first_evaluation + static_cast<long>(rounds[r - 1].batch.size() / kGenes) ==
                      rounds[r].first_evaluation;
}

EmitterStage ending_of(const WatchedRun& run, long id) {
  for (const EmitterRecord& emitter : run.emitters)
    if (emitter.id == id) return emitter.stage;
  ADD_FAILURE() << "no emitter " << id;
  return EmitterStage::candidate;
}

// How often the cases of the rule were met.
struct RoundCounts {
  std::size_t full = 0;     // every slot taken
  std::size_t short_ = 0;   // fewer emitters than slots
  std::size_t refills = 0;  // an emitter picked while others ran on
};

// Checks every round of `run` against the rule.
void expect_the_round_rule(const WatchedRun& run, std::size_t parallel, long total, RoundCounts& counts) {
  for (std::size_t r = 0; r < run.rounds.size(); ++r) {
    const EmitterRound& round = run.rounds[r];
    SCOPED_TRACE(round.first_evaluation);
    // As many running as there are slots, or as there are emitters.
    EXPECT_EQ(round.drawn.size(), std::min(parallel, round.alive));
    counts.full += round.drawn.size() == parallel;
    counts.short_ += round.drawn.size() < parallel;
    const std::vector<long> order = batch_order(round);
    ASSERT_EQ(order.size(), round.drawn.size()) << "the batch is not the running emitters' children";
    // 12 children each, but for the budget's last round.
    const std::size_t children = round.batch.size() / kGenes;
    const bool last = r + 1 == run.rounds.size() && round.first_evaluation + static_cast<long>(children) == total;
    if (!last) {
      EXPECT_EQ(children, kChildren * round.drawn.size());
    }
    // An emitter still running one batch later keeps its place ahead of the
    // ones picked since; the others ended by stagnation.
    if (!follows(run.rounds, r)) continue;
    std::vector<long> kept;
    for (long id : batch_order(run.rounds[r - 1]))
      if (std::find(order.begin(), order.end(), id) != order.end())
        kept.push_back(id);
      else
        EXPECT_EQ(ending_of(run, id), EmitterStage::terminated) << "emitter " << id;
    // (Those the budget left without children are in no known order.)
    const std::size_t drew = std::count_if(round.drawn.begin(), round.drawn.end(),
                                           [](const auto& emitter) { return !emitter.second.empty(); });
    counts.refills += kept.size() < order.size() && !kept.empty();
    kept.resize(std::min(kept.size(), drew));
    EXPECT_TRUE(std::equal(kept.begin(), kept.end(), order.begin())) << "emitters reordered";
  }
}

TEST(ParallelEmitters, ARoundIsOneBatchOfTheChildrenOfUpToNEmittersInPickOrder) {
  const long total = 30000;
  for (std::size_t parallel : {std::size_t{1}, std::size_t{4}}) {
    RoundCounts counts;
    for (const std::vector<RewardArea>& areas : {kEdgeArea, kWideArea}) {
      SCOPED_TRACE(std::to_string(parallel) + " at a time, area radius " + std::to_string(areas[0].radius));
      const WatchedRun run = watched_run(parallel, total, areas);
      ASSERT_FALSE(run.rounds.empty());
      expect_the_round_rule(run, parallel, total, counts);
    }
    EXPECT_GT(counts.full, 10u);
    if (parallel > 1) {
      EXPECT_GT(counts.short_, 10u);
      EXPECT_GE(counts.refills, 5u);
    }
  }
}

TEST(ParallelEmitters, TheBudgetCutsTheChildrenOfTheLastEmittersPicked) {
  // A budget that ends 17 children into a round of 4 (12 + 5 of 48). The
  // round is taken far enough into its phase that the smaller budget cannot
  // have changed the bootstraps before it: the run is the same up to there.
  const long into_round = 17;
  const WatchedRun uncut = watched_run(4, 30000, kWideArea);
  long total = 0, phase_start = 0;
  for (std::size_t r = 0; r < uncut.rounds.size() && total == 0; ++r) {
    const EmitterRound& round = uncut.rounds[r];
    if (!follows(uncut.rounds, r)) phase_start = round.first_evaluation;
    if (round.drawn.size() == 4 && round.first_evaluation - phase_start >= 66)
      total = round.first_evaluation + into_round;
  }
  ASSERT_GT(total, 0);
  const WatchedRun cut = watched_run(4, total, kWideArea);
  const EmitterRound& last = cut.rounds.back();
  ASSERT_EQ(last.first_evaluation + into_round, total);
  ASSERT_EQ(last.drawn.size(), 4u);
  ASSERT_EQ(batch_order(last).size(), 4u);
  std::vector<std::size_t> sizes;
  for (long id : batch_order(last))
    for (const auto& [drawn_id, children] : last.drawn)
      if (drawn_id == id) sizes.push_back(children.size() / kGenes);
  EXPECT_EQ(sizes, (std::vector<std::size_t>{12, 5, 0, 0}));
  // What came before is the uncut run's.
  for (std::size_t r = 0; r + 1 < cut.rounds.size(); ++r) EXPECT_EQ(cut.rounds[r].batch, uncut.rounds[r].batch);
  // The emitters that drew nothing are paused, not finished.
  for (long id : batch_order(last)) EXPECT_EQ(ending_of(cut, id), EmitterStage::buffered) << id;
}

}  // namespace
}  // namespace serene
