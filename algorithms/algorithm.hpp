#pragma once
// What every search algorithm offers the experiment driver: spend a budget,
// then hand back the archives it returns as its result, plus any tables and
// figures of its own (plain data: the driver formats and writes them).
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "algorithms/evaluation_budget.hpp"
#include "algorithms/policy_set.hpp"

namespace serene {

// The settings of docs/spec.md §4 that several algorithms share, passed as
// `shared` (beside a plug-in's `own`); each algorithm's own settings go to its
// constructor.
struct AlgorithmSettings {
  std::uint64_t seed = 0;
  int population = 100;          // M
  int offspring_per_parent = 2;  // m
  double sigma = 0.05;           // mutation (the paper's appendix says 0.5)
  int archive_additions = 5;     // N_Q
  int novelty_k = 15;
};

// The defaults with a given seed.
inline AlgorithmSettings settings_with_seed(std::uint64_t seed) {
  AlgorithmSettings shared;
  shared.seed = seed;
  return shared;
}

struct NamedArchive {
  std::string name;  // output file stem, e.g. "novelty_archive"
  const PolicySet* policies;
};

// An extra output table, e.g. SERENE's emitter log.
using TableCell = std::variant<long, double, std::string>;
struct NamedTable {
  std::string name;  // output file stem, e.g. "emitters"
  std::vector<std::string> columns;
  std::vector<std::vector<TableCell>> rows;
};

// A figure of the finished run for summary.json.
struct NamedValue {
  std::string name;
  double value;
};

class Algorithm {
 public:
  virtual ~Algorithm() = default;
  // Runs until the budget is spent.
  virtual void run(EvaluationBudget& budget) = 0;
  virtual std::vector<NamedArchive> archives() const = 0;
  virtual std::vector<NamedTable> tables() const { return {}; }
  virtual std::vector<NamedValue> summary() const { return {}; }
};

}  // namespace serene
