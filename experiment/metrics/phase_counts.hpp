#pragma once
// Evaluations spent in each phase of an algorithm that declares phases
// (SERENE), counted by observing its budget.
#include <string>
#include <vector>

#include "algorithms/evaluation_budget.hpp"

namespace serene {

class PhaseCounts : public BudgetObserver {
 public:
  void phases_declared(const std::vector<std::string>& names) override {
    names_ = names;
    counts_.assign(names.size(), 0);
    phase_ = 0;
  }
  void phase_entered(std::size_t phase) override { phase_ = phase; }
  void evaluated(const Evaluations&, std::size_t, long) override {
    if (!counts_.empty()) ++counts_[phase_];
  }

  // Empty for an algorithm without phases.
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<long>& counts() const { return counts_; }
  // The phase the algorithm is in (0 until it enters another).
  std::size_t current() const { return phase_; }

 private:
  std::vector<std::string> names_;
  std::vector<long> counts_;
  std::size_t phase_ = 0;
};

}  // namespace serene
