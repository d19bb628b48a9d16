#pragma once

#include <functional>

#include "algorithms/emitter.hpp"
#include "algorithms/evaluation_budget.hpp"
#include "engine/random.hpp"

namespace serene::testing {

// One generation of a lone running emitter, through the path Serene takes
// (draw_children, one evaluated batch, absorb_children), so that the tests
// exercise the code the runs use.
inline void run_emitter_generation(Emitter& emitter, Random& random, EvaluationBudget& budget, PolicySet& reward_archive,
                                   const std::function<double(const double* bd)>& novelty) {
  const std::size_t drawn = emitter.draw_children(random, budget.remaining());
  PolicySet batch(emitter.population().genome_size());
  for (std::size_t c = 0; c < drawn; ++c) batch.genomes.append_row(emitter.offspring().genomes.row(c));
  budget.evaluate(batch);
  emitter.absorb_children(random, batch, 0, reward_archive, novelty);
}

}  // namespace serene::testing
