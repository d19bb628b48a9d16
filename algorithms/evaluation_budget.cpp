#include "algorithms/evaluation_budget.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace serene {

EvaluationBudget::EvaluationBudget(BatchEvaluator& evaluator, long budget) : evaluator_(evaluator), budget_(budget) {
  if (budget <= 0) throw std::invalid_argument("budget must be positive");
}

void EvaluationBudget::evaluate(PolicySet& policies) {
  const std::size_t count = policies.genomes.rows();
  if (static_cast<long>(count) > remaining())
    throw std::logic_error("batch of " + std::to_string(count) + " exceeds the remaining budget of " +
                           std::to_string(remaining()));
  const double* genes = policies.genomes.data();
  for (std::size_t g = 0; g < count * policies.genome_size(); ++g)
    if (!std::isfinite(genes[g]))
      throw std::runtime_error("non-finite gene in genome " + std::to_string(g / policies.genome_size()) +
                               " of a batch");
  const auto start = std::chrono::steady_clock::now();
  evaluator_.evaluate(policies.genomes, policies.outcomes);
  evaluation_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (policies.outcomes.bd_dims != evaluator_.problem().bd_dims())
    throw std::logic_error("the evaluator returned BDs of " + std::to_string(policies.outcomes.bd_dims) +
                           " dimensions for a problem of " + std::to_string(evaluator_.problem().bd_dims()));
  for (double value : policies.outcomes.bd)
    if (!std::isfinite(value)) throw std::runtime_error("evaluation produced a non-finite BD or reward");
  for (double reward : policies.outcomes.reward)
    if (!std::isfinite(reward)) throw std::runtime_error("evaluation produced a non-finite BD or reward");

  policies.evaluation.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    policies.evaluation[i] = used_;
    for (BudgetObserver* observer : observers_) observer->evaluated(policies.outcomes, i, used_);
    ++used_;
  }
  for (BudgetObserver* observer : observers_) observer->batch_evaluated(used_, budget_);
}

void EvaluationBudget::set_phases(const std::vector<std::string>& names) {
  if (used_ > 0) throw std::logic_error("phases must be declared before the first evaluation");
  phases_ = names.size();
  for (BudgetObserver* observer : observers_) observer->phases_declared(names);
}

void EvaluationBudget::enter_phase(std::size_t phase) {
  if (phase >= phases_) throw std::logic_error("phase " + std::to_string(phase) + " was not declared");
  for (BudgetObserver* observer : observers_) observer->phase_entered(phase);
}

}  // namespace serene
