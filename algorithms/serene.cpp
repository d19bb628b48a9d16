#include "algorithms/serene.hpp"

#include <algorithm>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "algorithms/pareto.hpp"
#include "algorithms/stagnation.hpp"
#include "engine/bd_columns.hpp"

namespace serene {

namespace {

EmitterSettings emitter_settings(const AlgorithmSettings& shared, const SereneSettings& serene,
                                 std::size_t genome_size) {
  EmitterSettings result;
  result.population = serene.emitter_population;
  result.offspring_per_member = shared.offspring_per_parent;
  result.bootstrap_generations = serene.bootstrap_generations;
  result.stagnation_window = serene.stagnation_window > 0
                                 ? serene.stagnation_window
                                 : stagnation_window(genome_size, serene.emitter_population);
  result.novelty_samples = shared.archive_additions;
  result.improvement_baseline = serene.improvement_baseline;
  result.sigma_scale = serene.emitter_sigma_scale;
  return result;
}

}  // namespace

std::vector<std::string> serene_phase_names() { return {"exploration", "bootstrap", "emitter"}; }

Serene::Serene(const AlgorithmSettings& shared, const SereneSettings& serene, std::size_t genome_size)
    : shared_(shared),
      serene_(serene),
      emitter_settings_(emitter_settings(shared, serene, genome_size)),
      ns_(shared, genome_size),
      reward_archive_(genome_size) {
  if (serene.chunk < 3) throw std::invalid_argument("SERENE needs a chunk of at least 3 evaluations");
  if (serene.emitter_population < 1) throw std::invalid_argument("SERENE needs an emitter population of at least 1");
  if (serene.parallel_emitters < 1) throw std::invalid_argument("SERENE needs at least 1 emitter running at a time");
  if (serene.bootstrap_generations < 2) throw std::invalid_argument("SERENE needs at least 2 bootstrap generations");
  if (emitter_settings_.stagnation_window < 2 * kStagnationEnds)
    throw std::invalid_argument("SERENE needs a stagnation window of at least 40 generations");
  ns_.set_extra_reference(&reward_archive_);
}

void Serene::run(EvaluationBudget& budget) {
  reward_areas_ = budget.problem().reward_areas;
  budget.set_phases(serene_phase_names());
  while (!budget.exhausted()) {
    explore(budget);
    if (!budget.exhausted() && (!candidates_.empty() || !emitters_.empty())) exploit(budget);
  }
}

void Serene::explore(EvaluationBudget& budget) {
  budget.enter_phase(static_cast<std::size_t>(SerenePhase::exploration));
  const long start = budget.used();
  if (!initialized_) {
    ns_.initialize(budget);
    collect_rewarded(ns_.population(), {&ns_.population()});
    initialized_ = true;
  }
  // Whole generations, as NS runs them: the last one may end past the chunk.
  while (budget.used() - start < serene_.chunk && !budget.exhausted()) {
    ns_.step(budget);
    collect_rewarded(ns_.offspring(), {&ns_.parents(), &ns_.offspring()});
  }
  phases_.push_back({SerenePhase::exploration, start, budget.used() - start});
}

void Serene::collect_rewarded(const PolicySet& evaluated, const std::vector<const PolicySet*>& generation) {
  const bool at_discovery = serene_.emitter_sigma_at == EmitterSigmaAt::discovery;
  for (std::size_t i = 0; i < evaluated.size(); ++i)
    if (evaluated.outcomes.reward[i] > 0) {
      const double sigma =
          at_discovery ? initial_emitter_sigma(evaluated.genomes.row(i), evaluated.evaluation[i], generation) : 0.0;
      candidates_.push_back({reward_archive_.size(), sigma});
      reward_archive_.append(evaluated, i);
    }
}

void Serene::exploit(EvaluationBudget& budget) {
  for (Emitter& emitter : emitters_) emitter.begin_phase();
  const long chunk = serene_.chunk;
  // The bootstraps' share: the first K/3 (the paper), or all but the last
  // K/3 (the released code: it bootstraps while more than K/3 is left).
  const long share = serene_.bootstrap_rule == BootstrapRule::paper ? chunk / 3 : chunk - chunk / 3;
  const long spent = bootstrap(budget, share);
  run_emitters(budget, chunk - spent);
}

long Serene::bootstrap(EvaluationBudget& budget, long share) {
  budget.enter_phase(static_cast<std::size_t>(SerenePhase::bootstrap));
  const long start = budget.used();
  // Candidates most novel w.r.t. the reward archive first (each one is a
  // member of it); equal novelty keeps the order they were met in.
  std::vector<double> novelty(candidates_.size());
  if (!candidates_.empty()) {
    const NoveltyIndex rewarded(reward_archive_.outcomes.bd.data(), reward_archive_.size(), reward_archive_.bd_dims(),
                                shared_.novelty_k);
    for (std::size_t c = 0; c < candidates_.size(); ++c) novelty[c] = rewarded.of_member(candidates_[c].row);
  }
  std::vector<std::size_t> order(candidates_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return novelty[a] > novelty[b]; });

  std::vector<bool> used(candidates_.size(), false);
  Random& random = ns_.random();
  // A bootstrap runs whole or not at all: what the budget cannot hold is left to the next phase.
  const long cost = bootstrap_evaluations(emitter_settings_);
  for (std::size_t next = 0; next < order.size() && budget.used() - start < share && budget.remaining() >= cost;
       ++next) {
    const Candidate& candidate = candidates_[order[next]];
    const std::size_t row = candidate.row;
    const double sigma = serene_.emitter_sigma_at == EmitterSigmaAt::discovery
                             ? candidate.sigma
                             : initial_emitter_sigma(reward_archive_.genomes.row(row), reward_archive_.evaluation[row],
                                                     {&ns_.population(), &ns_.offspring()});
    Emitter emitter(next_emitter_id_++, reward_archive_, row, sigma, emitter_settings_);
    used[order[next]] = true;
    emitter.bootstrap(random, budget, reward_archive_);
    if (emitter.stage() == EmitterStage::buffered)
      emitters_.push_back(std::move(emitter));
    else
      finished_.push_back(emitter.record());
  }
  std::vector<Candidate> waiting;
  for (std::size_t c = 0; c < candidates_.size(); ++c)
    if (!used[c]) waiting.push_back(candidates_[c]);
  candidates_ = std::move(waiting);
  phases_.push_back({SerenePhase::bootstrap, start, budget.used() - start});
  return budget.used() - start;
}

long Serene::run_emitters(EvaluationBudget& budget, long share) {
  budget.enter_phase(static_cast<std::size_t>(SerenePhase::emitter));
  const long start = budget.used();
  // Novelty against NS's reference set (population, offspring, novelty
  // archive, reward archive last) as it stands after the bootstraps, as in
  // the released code: one KD-tree for the whole step.
  ns_.gather_reference_bds(reference_bds_);
  const std::size_t dims = ns_.population().bd_dims();
  const NoveltyIndex reference(reference_bds_.data(), reference_bds_.size() / dims, dims, shared_.novelty_k);
  const std::size_t reward_offset = reference_bds_.size() / dims - reward_archive_.size();
  const bool drop_nearest = serene_.novelty_exclusion == NoveltyExclusion::nearest;
  const std::function<double(const double*)> novelty = [&](const double* bd) {
    return drop_nearest ? reference.of_point_dropping_nearest(bd) : reference.of_point(bd);
  };
  // Up to N emitters run side by side, picked one after another; a slot
  // that frees up is filled before the next round (N = 1: the paper's schedule).
  std::vector<long> running;
  while (budget.used() - start < share && !budget.exhausted()) {
    while (running.size() < serene_.parallel_emitters && running.size() < emitters_.size()) {
      Emitter& emitter = emitters_[pick_emitter()];
      emitter.pick(reference.of_member(reward_offset + emitter.ancestor_row()));
      running.push_back(emitter.id());
    }
    if (running.empty()) break;
    emitter_round(budget, running, novelty);
  }
  for (long id : running) emitters_[emitter_index(id)].pause();
  phases_.push_back({SerenePhase::emitter, start, budget.used() - start});
  return budget.used() - start;
}

void Serene::emitter_round(EvaluationBudget& budget, std::vector<long>& running,
                           const std::function<double(const double* bd)>& novelty) {
  Random& random = ns_.random();
  // What the budget cannot hold is cut from the last emitters picked; one
  // left with no children sits the round out.
  PolicySet batch(ns_.population().genome_size());
  for (long id : running) {
    Emitter& emitter = emitters_[emitter_index(id)];
    const long room = budget.remaining() - static_cast<long>(batch.genomes.rows());
    const std::size_t drawn = emitter.draw_children(random, room);
    for (std::size_t c = 0; c < drawn; ++c) batch.genomes.append_row(emitter.offspring().genomes.row(c));
  }
  budget.evaluate(batch);
  std::vector<long> still_running;
  std::size_t first = 0;
  for (long id : running) {
    const std::size_t index = emitter_index(id);
    Emitter& emitter = emitters_[index];
    const std::size_t children = emitter.offspring().genomes.rows();
    if (children > 0) {
      emitter.absorb_children(random, batch, first, reward_archive_, novelty);
      first += children;
    }
    if (children > 0 && emitter.stagnated()) {
      const PolicySet& samples = emitter.terminate();
      for (std::size_t s = 0; s < samples.size(); ++s) ns_.add_to_archive(samples, s);
      finish_emitter(index);
    } else {
      still_running.push_back(id);
    }
  }
  running = std::move(still_running);
}

std::size_t Serene::pick_emitter() {
  // The first Pareto front of the buffered emitters on (novelty of the
  // ancestor w.r.t. the reward archive as it is now, improvement); one of
  // it, uniformly.
  const NoveltyIndex rewarded(reward_archive_.outcomes.bd.data(), reward_archive_.size(), reward_archive_.bd_dims(),
                                shared_.novelty_k);
  std::vector<std::size_t> buffered;
  std::vector<std::array<double, 2>> points;
  for (std::size_t e = 0; e < emitters_.size(); ++e)
    if (emitters_[e].stage() == EmitterStage::buffered) {
      buffered.push_back(e);
      points.push_back({rewarded.of_member(emitters_[e].ancestor_row()), emitters_[e].improvement()});
    }
  const std::vector<std::size_t> front = first_pareto_front(points);
  return buffered[front[ns_.random().below(front.size())]];
}

std::size_t Serene::emitter_index(long id) const {
  const auto found =
      std::find_if(emitters_.begin(), emitters_.end(), [id](const Emitter& emitter) { return emitter.id() == id; });
  if (found == emitters_.end()) throw std::logic_error("no emitter " + std::to_string(id) + " in the buffer");
  return static_cast<std::size_t>(found - emitters_.begin());
}

void Serene::finish_emitter(std::size_t index) {
  finished_.push_back(emitters_[index].record());
  emitters_.erase(emitters_.begin() + static_cast<long>(index));
}

std::vector<EmitterRecord> Serene::emitter_records() const {
  std::vector<EmitterRecord> records = finished_;
  for (const Emitter& emitter : emitters_) records.push_back(emitter.record());
  std::sort(records.begin(), records.end(),
            [](const EmitterRecord& a, const EmitterRecord& b) { return a.id < b.id; });
  return records;
}

std::vector<NamedTable> Serene::tables() const {
  NamedTable table{"emitters", {"emitter", "ancestor_evaluation"}, {}};
  for (const std::string& name : bd_column_names(ns_.population().bd_dims(), "ancestor_"))
    table.columns.push_back(name);
  table.columns.insert(table.columns.end(),
                       {"ancestor_reward", "area", "sigma", "ancestor_novelty", "bootstrap_improvement", "improvement",
                        "generations", "evaluations", "best_reward", "novelty_candidates", "ending"});
  for (const EmitterRecord& e : emitter_records()) {
    std::vector<TableCell> row{e.id, e.ancestor_evaluation};
    row.insert(row.end(), e.ancestor_bd.begin(), e.ancestor_bd.end());
    row.insert(row.end(), {e.ancestor_reward, static_cast<long>(e.area), e.sigma, e.ancestor_novelty,
                           e.bootstrap_improvement, e.improvement, e.generations, e.evaluations, e.best_reward,
                           e.novelty_candidates, emitter_ending(e.stage)});
    table.rows.push_back(std::move(row));
  }
  return {table};
}

std::vector<NamedValue> Serene::summary() const {
  const std::vector<EmitterRecord> records = emitter_records();
  double discarded = 0, terminated = 0, alive = 0, exploitation_phases = 0;
  std::vector<double> area_evaluations(reward_areas_, 0.0);
  for (const EmitterRecord& e : records) {
    discarded += e.stage == EmitterStage::discarded;
    terminated += e.stage == EmitterStage::terminated;
    alive += e.stage == EmitterStage::buffered || e.stage == EmitterStage::running;
    if (e.area >= 0 && e.area < reward_areas_) area_evaluations[e.area] += e.evaluations;
  }
  for (const PhaseRecord& phase : phases_) exploitation_phases += phase.phase == SerenePhase::bootstrap;
  std::vector<NamedValue> values = {{"emitters", static_cast<double>(records.size())},
                                    {"emitters_discarded_at_bootstrap", discarded},
                                    {"emitters_terminated_stagnation", terminated},
                                    {"emitters_alive_at_end", alive},
                                    {"candidates_waiting", static_cast<double>(candidates_.size())},
                                    {"exploitation_phases", exploitation_phases}};
  for (int a = 0; a < reward_areas_; ++a)
    values.push_back({"emitter_evaluations_area_" + std::to_string(a), area_evaluations[a]});
  return values;
}

}  // namespace serene
