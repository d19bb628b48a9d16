// A user's own task with a 3-D behaviour descriptor, searched by the
// installed library's novelty search: exits 0 if the archive it returns
// holds 3-D BDs inside the task's box.
#include <cmath>
#include <iostream>

#include "algorithms/evaluation_budget.hpp"
#include "algorithms/novelty_search.hpp"
#include "engine/evaluation.hpp"

namespace {

// BD: the first three genes squashed into [0, 1]^3; no reward anywhere.
class CubeTask : public serene::BatchEvaluator {
 public:
  CubeTask() {
    problem_.genome_size = 5;
    problem_.bd_lower = {0.0, 0.0, 0.0};
    problem_.bd_upper = {1.0, 1.0, 1.0};
  }
  const serene::ProblemInfo& problem() const override { return problem_; }
  void evaluate(const serene::GenomeMatrix& genomes, serene::Evaluations& out) override {
    out.bd_dims = problem_.bd_dims();
    out.resize(genomes.rows(), 0);
    for (std::size_t i = 0; i < genomes.rows(); ++i) {
      for (std::size_t d = 0; d < out.bd_dims; ++d) out.bd_of(i)[d] = (std::tanh(genomes.row(i)[d]) + 1) / 2;
      out.reward[i] = 0.0;
      out.area[i] = -1;
    }
  }

 private:
  serene::ProblemInfo problem_;
};

}  // namespace

int main() {
  CubeTask task;
  serene::EvaluationBudget budget(task, 2000);
  serene::NoveltySearch search(serene::settings_with_seed(1), task.problem().genome_size);
  search.run(budget);
  const serene::PolicySet& archive = search.archive();
  bool inside = archive.size() > 0 && archive.bd_dims() == 3;
  for (double value : archive.outcomes.bd) inside = inside && value >= 0.0 && value <= 1.0;
  std::cout << "serene_consumer: " << archive.size() << " policies archived, BDs of " << archive.bd_dims()
            << " dimensions\n";
  return inside ? 0 : 1;
}
