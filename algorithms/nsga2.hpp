#pragma once
// NSGA-II on (novelty, reward), both maximised (docs/spec.md §4): Novelty Search's
// loop, offspring, reference set and archive unchanged, with survivors chosen
// by non-dominated sorting and crowding distance instead of novelty alone.
#include <array>
#include <vector>

#include "algorithms/novelty_search.hpp"

namespace serene {

// Deb's elitist selection: whole fronts, best first, while they fit; the
// front that does not fit is cut by crowding distance, largest first. Ties
// keep the lower index (parents before offspring). Returns `count` indices of
// `objectives`: the whole fronts in index order, then the cut front's picks.
std::vector<std::size_t> nsga2_survivors(const std::vector<std::array<double, 2>>& objectives, std::size_t count);

class Nsga2 : public NoveltySearch {
 public:
  using NoveltySearch::NoveltySearch;

 protected:
  std::vector<std::size_t> select_survivors(const std::vector<double>& novelty, std::size_t count) const override;
};

}  // namespace serene
