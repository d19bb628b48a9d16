#pragma once
// An emitter's improvement (paper eq. 3, docs/spec.md §4): how much the mean reward
// of its populations rose over the generations it ran.
#include <cstddef>
#include <vector>

namespace serene {

// `population_rewards[g]` is the mean reward of the emitter's population at
// generation g (every population has M_E members, so a mean of these means is
// the mean over the members). Over the generations since `first`: the mean of
// the last lambda/2 minus the mean of the first lambda/2; with fewer than
// lambda generations, h = half of them on each side (so the two ends never
// overlap). 0 when fewer than 2 generations ran since `first`.
double emitter_improvement(const std::vector<double>& population_rewards, std::size_t first,
                           int bootstrap_generations);

}  // namespace serene
