#pragma once
// The only way an algorithm evaluates policies: it counts every evaluation
// against the budget, refuses non-finite genomes and outcomes, and tells its
// observers of every evaluation and every batch (the harness's metrics log
// and progress line observe it). An algorithm with phases (SERENE) names them
// and says when it enters one; observers count by phase if they need to.
#include <string>
#include <vector>

#include "algorithms/policy_set.hpp"

namespace serene {

class BudgetObserver {
 public:
  virtual ~BudgetObserver() = default;
  // The algorithm's phases, declared before its first evaluation; until it
  // enters another, its evaluations count towards phase 0.
  virtual void phases_declared(const std::vector<std::string>& /*names*/) {}
  virtual void phase_entered(std::size_t /*phase*/) {}
  // Policy i of the batch was the run's evaluation number `evaluation` (from 0).
  virtual void evaluated(const Evaluations& /*batch*/, std::size_t /*i*/, long /*evaluation*/) {}
  // After every batch, with the evaluations used so far and the budget.
  virtual void batch_evaluated(long /*used*/, long /*budget*/) {}
};

class EvaluationBudget {
 public:
  EvaluationBudget(BatchEvaluator& evaluator, long budget);

  const ProblemInfo& problem() const { return evaluator_.problem(); }
  long budget() const { return budget_; }
  long used() const { return used_; }
  long remaining() const { return budget_ - used_; }
  bool exhausted() const { return used_ >= budget_; }

  // Evaluates every genome row of `policies` (at most remaining() rows) and
  // fills its outcomes and evaluation indices.
  void evaluate(PolicySet& policies);

  void set_phases(const std::vector<std::string>& names);
  void enter_phase(std::size_t phase);

  // Observers are told in the order they were added; each must outlive the run.
  void add_observer(BudgetObserver& observer) { observers_.push_back(&observer); }
  double evaluation_seconds() const { return evaluation_seconds_; }

 private:
  BatchEvaluator& evaluator_;
  long budget_;
  long used_ = 0;
  double evaluation_seconds_ = 0.0;
  std::size_t phases_ = 0;
  std::vector<BudgetObserver*> observers_;
};

}  // namespace serene
