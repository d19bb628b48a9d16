// Novelty of an NS generation (300 members) against reference sets of
// growing size: KD-tree rebuilt per generation (as NS does), brute force, and
// an incremental archive tree.
#include <benchmark/benchmark.h>

#include <nanoflann.hpp>

#include <algorithm>
#include <memory>
#include <vector>

#include "algorithms/novelty.hpp"
#include "engine/random.hpp"

namespace serene {
namespace {

std::vector<double> random_bds(std::size_t count) {
  Random random(2);
  std::vector<double> bds(2 * count);
  for (double& v : bds) v = random.uniform();
  return bds;
}

void BM_NoveltyKdTree(benchmark::State& state) {
  const std::vector<double> bds = random_bds(state.range(0));
  for (auto _ : state) {
    const NoveltyIndex index(bds.data(), bds.size() / 2, 2);
    double sum = 0;
    for (std::size_t i = 0; i < 300; ++i) sum += index.of_member(i);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 300);
}
BENCHMARK(BM_NoveltyKdTree)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

void BM_NoveltyBruteForce(benchmark::State& state) {
  const std::vector<double> bds = random_bds(state.range(0));
  for (auto _ : state) {
    double sum = 0;
    for (std::size_t i = 0; i < 300; ++i) sum += brute_force_novelty_of_member(bds.data(), bds.size() / 2, 2, i);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 300);
}
BENCHMARK(BM_NoveltyBruteForce)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace serene

namespace serene {
namespace {

// The alternative to rebuilding: a dynamic KD-tree (nanoflann's logarithmic
// forest) over the novelty archive that only grows by N_Q = 5 points a
// generation, plus a small tree over the 300 of population + offspring; each
// query merges the k nearest of both (ties aside, the same novelty).
// Argument: archive size.
struct GrowingBds {
  std::vector<double> bds;
  std::size_t kdtree_get_point_count() const { return bds.size() / 2; }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return bds[2 * i + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using DynamicTree = nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, GrowingBds>,
                                                                GrowingBds, 2, std::size_t>;
using StaticTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, GrowingBds>, GrowingBds, 2, std::size_t>;

void BM_NoveltyArchiveIncremental(benchmark::State& state) {
  const std::size_t archive_size = state.range(0);
  constexpr int k = kNoveltyNeighbours;
  Random random(3);
  GrowingBds archive{random_bds(archive_size)};
  const GrowingBds population{random_bds(300)};
  auto tree = std::make_unique<DynamicTree>(2, archive, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  std::vector<std::size_t> indices(k + 1);
  std::vector<double> from_archive(k + 1), from_generation(k + 1), merged(2 * k + 2);
  for (auto _ : state) {
    if (archive.kdtree_get_point_count() > archive_size + 1000) {  // keep the size near the argument
      state.PauseTiming();
      archive.bds.resize(2 * archive_size);
      tree = std::make_unique<DynamicTree>(2, archive, nanoflann::KDTreeSingleIndexAdaptorParams(16));
      state.ResumeTiming();
    }
    const std::size_t before = archive.kdtree_get_point_count();
    for (int a = 0; a < 10; ++a) archive.bds.push_back(random.uniform());
    tree->addPoints(before, before + 4);
    StaticTree local(2, population, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    local.buildIndex();
    double sum = 0;
    for (std::size_t i = 0; i < 300; ++i) {
      const double* query = &population.bds[2 * i];
      nanoflann::KNNResultSet<double, std::size_t> far(k), near(k + 1);
      far.init(indices.data(), from_archive.data());
      tree->findNeighbors(far, query, nanoflann::SearchParams());
      near.init(indices.data(), from_generation.data());
      local.findNeighbors(near, query, nanoflann::SearchParams());
      // The generation's own list holds the query itself at distance 0: drop it.
      std::copy(from_archive.begin(), from_archive.begin() + far.size(), merged.begin());
      std::copy(from_generation.begin() + 1, from_generation.begin() + near.size(), merged.begin() + far.size());
      const std::size_t n = far.size() + near.size() - 1;
      std::sort(merged.begin(), merged.begin() + n);
      sum += mean_distance(merged.data(), std::min<std::size_t>(n, k));
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 300);
}
BENCHMARK(BM_NoveltyArchiveIncremental)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace serene
