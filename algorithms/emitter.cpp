#include "algorithms/emitter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "algorithms/genome_ops.hpp"
#include "algorithms/improvement.hpp"
#include "algorithms/stagnation.hpp"

namespace serene {

namespace {

const char* stage_name(EmitterStage stage) {
  switch (stage) {
    case EmitterStage::candidate: return "candidate";
    case EmitterStage::buffered: return "buffered";
    case EmitterStage::running: return "running";
    case EmitterStage::discarded: return "discarded";
    case EmitterStage::terminated: return "terminated";
  }
  return "unknown";
}

double genome_distance(const double* a, const double* b, std::size_t size) {
  double sum = 0.0;
  for (std::size_t g = 0; g < size; ++g) {
    const double diff = a[g] - b[g];
    sum += diff * diff;
  }
  return std::sqrt(sum);
}

double mean_reward(const PolicySet& policies) {
  double sum = 0.0;
  for (double reward : policies.outcomes.reward) sum += reward;
  return sum / static_cast<double>(policies.size());
}

}  // namespace

std::string emitter_ending(EmitterStage stage) {
  switch (stage) {
    case EmitterStage::discarded: return "discarded_at_bootstrap";
    case EmitterStage::terminated: return "terminated_stagnation";
    default: return "alive_at_end";
  }
}

double initial_emitter_sigma(const double* ancestor, long ancestor_evaluation,
                             const std::vector<const PolicySet*>& neighbours) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const PolicySet* policies : neighbours)
    for (std::size_t j = 0; j < policies->size(); ++j)
      if (policies->evaluation[j] != ancestor_evaluation)
        nearest = std::min(nearest, genome_distance(ancestor, policies->genomes.row(j), policies->genome_size()));
  const double sigma = nearest / 3;
  return sigma > 0 && std::isfinite(sigma) ? sigma : kFallbackEmitterSigma;
}

Emitter::Emitter(long id, const PolicySet& source, std::size_t row, double sigma, const EmitterSettings& settings)
    : settings_(settings),
      mutation_sigma_(settings.sigma_scale == EmitterSigmaScale::distance
                          ? sigma / std::sqrt(static_cast<double>(source.genome_size()))
                          : sigma),
      ancestor_row_(row),
      ancestor_(source.genome_size()),
      population_(source.genome_size()),
      offspring_(source.genome_size()),
      novelty_sample_(source.genome_size()) {
  if (settings.population < 1 || settings.offspring_per_member < 1 || settings.bootstrap_generations < 2 ||
      settings.novelty_samples < 0)
    throw std::invalid_argument("an emitter needs M_E >= 1, m >= 1, lambda >= 2 and N_Q >= 0");
  if (!(sigma > 0) || !std::isfinite(sigma)) throw std::invalid_argument("an emitter needs a positive sigma");
  ancestor_.append(source, row);
  record_.id = id;
  record_.ancestor_evaluation = ancestor_.evaluation[0];
  record_.ancestor_bd.assign(ancestor_.bd(0), ancestor_.bd(0) + ancestor_.bd_dims());
  record_.ancestor_reward = ancestor_.outcomes.reward[0];
  record_.area = ancestor_.outcomes.area[0];
  record_.sigma = sigma;
  record_.best_reward = record_.ancestor_reward;
}

long bootstrap_evaluations(const EmitterSettings& settings) {
  return settings.population +
         static_cast<long>(settings.bootstrap_generations - 1) * settings.offspring_per_member * settings.population;
}

void Emitter::bootstrap(Random& random, EvaluationBudget& budget, PolicySet& reward_archive) {
  expect(EmitterStage::candidate, "bootstrap");
  if (budget.remaining() < bootstrap_evaluations(settings_))
    throw std::logic_error("the budget left cannot hold an emitter's bootstrap");
  const std::size_t genes = ancestor_.genome_size();
  population_.genomes.resize(settings_.population, genes);
  for (int j = 0; j < settings_.population; ++j)
    mutate_genome(random, ancestor_.genomes.row(0), population_.genomes.row(j), genes, mutation_sigma_);
  budget.evaluate(population_);
  archive_rewarded(population_, reward_archive);
  record_generation(population_);
  for (int g = 1; g < settings_.bootstrap_generations; ++g) {
    mutate_parents(random, population_.genomes, settings_.offspring_per_member,
                   population_.size() * settings_.offspring_per_member, mutation_sigma_, offspring_.genomes);
    budget.evaluate(offspring_);
    archive_rewarded(offspring_, reward_archive);
    select_survivors();
  }
  record_.bootstrap_improvement = emitter_improvement(population_rewards_, 0, settings_.bootstrap_generations);
  record_.improvement = record_.bootstrap_improvement;
  record_.stage = record_.improvement > 0 ? EmitterStage::buffered : EmitterStage::discarded;
}

void Emitter::begin_phase() {
  expect(EmitterStage::buffered, "begin a phase");
  phase_start_ = population_rewards_.size() - 1;
}

void Emitter::pick(double ancestor_novelty) {
  expect(EmitterStage::buffered, "be picked");
  record_.ancestor_novelty = ancestor_novelty;
  record_.stage = EmitterStage::running;
}

std::size_t Emitter::draw_children(Random& random, long limit) {
  expect(EmitterStage::running, "step");
  const std::size_t count =
      std::min<long>(static_cast<long>(population_.size()) * settings_.offspring_per_member, limit);
  mutate_parents(random, population_.genomes, settings_.offspring_per_member, count, mutation_sigma_,
                 offspring_.genomes);
  return count;
}

void Emitter::absorb_children(Random& random, const PolicySet& batch, std::size_t first, PolicySet& reward_archive,
                              const std::function<double(const double* bd)>& novelty) {
  const std::size_t count = offspring_.genomes.rows();
  if (count == 0 || first + count > batch.size())
    throw std::logic_error("emitter " + std::to_string(record_.id) + " has no evaluated children to absorb");
  PolicySet children(batch.genome_size());
  for (std::size_t c = 0; c < count; ++c) children.append(batch, first + c);
  offspring_ = std::move(children);
  archive_rewarded(offspring_, reward_archive);
  for (std::size_t c = 0; c < offspring_.size(); ++c)
    if (novelty(offspring_.bd(c)) > record_.ancestor_novelty) offer_novelty_candidate(random, offspring_, c);
  select_survivors();
}

bool Emitter::stagnated() const {
  return has_stagnated(member_rewards_, settings_.population, settings_.stagnation_window);
}

const PolicySet& Emitter::terminate() {
  expect(EmitterStage::running, "terminate");
  record_.stage = EmitterStage::terminated;
  return novelty_sample_;
}

void Emitter::pause() {
  expect(EmitterStage::running, "pause");
  const std::size_t baseline = settings_.improvement_baseline == ImprovementBaseline::birth ? 0 : phase_start_;
  record_.improvement = emitter_improvement(population_rewards_, baseline, settings_.bootstrap_generations);
  record_.stage = EmitterStage::buffered;
}

void Emitter::expect(EmitterStage stage, const char* action) const {
  if (record_.stage != stage)
    throw std::logic_error(std::string("emitter ") + std::to_string(record_.id) + " cannot " + action + " while " +
                           stage_name(record_.stage));
}

void Emitter::select_survivors() {
  const std::size_t parents = population_.size();
  const std::size_t candidates = parents + offspring_.size();
  auto reward = [&](std::size_t j) {
    return j < parents ? population_.outcomes.reward[j] : offspring_.outcomes.reward[j - parents];
  };
  // Most rewarded first; equal rewards keep members before children.
  std::vector<std::size_t> order(candidates);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return reward(a) > reward(b); });
  PolicySet next(population_.genome_size());
  for (std::size_t s = 0; s < std::min<std::size_t>(settings_.population, candidates); ++s) {
    const std::size_t j = order[s];
    next.append(j < parents ? population_ : offspring_, j < parents ? j : j - parents);
  }
  population_ = std::move(next);
  record_generation(offspring_);
}

void Emitter::archive_rewarded(const PolicySet& evaluated, PolicySet& reward_archive) const {
  for (std::size_t i = 0; i < evaluated.size(); ++i)
    if (evaluated.outcomes.reward[i] > record_.best_reward) reward_archive.append(evaluated, i);
}

void Emitter::record_generation(const PolicySet& evaluated) {
  const auto& rewards = evaluated.outcomes.reward;
  const double best = *std::max_element(rewards.begin(), rewards.end());
  const auto& members = population_.outcomes.reward;
  member_rewards_.insert(member_rewards_.end(), members.begin(), members.end());
  population_rewards_.push_back(mean_reward(population_));
  record_.best_reward = std::max(record_.best_reward, best);
  record_.evaluations += static_cast<long>(evaluated.size());
  ++record_.generations;
}

void Emitter::offer_novelty_candidate(Random& random, const PolicySet& from, std::size_t i) {
  const std::size_t kept = settings_.novelty_samples;
  const std::size_t offered = static_cast<std::size_t>(record_.novelty_candidates++);
  if (offered < kept) {
    novelty_sample_.append(from, i);
    return;
  }
  const std::size_t slot = random.below(offered + 1);
  if (slot < kept) novelty_sample_.replace(slot, from, i);
}

}  // namespace serene
