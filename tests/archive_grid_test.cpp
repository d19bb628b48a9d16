// The cells of MAP-Elites' and CMA-ME's archive (docs/spec.md §4): a regular
// grid of --cells per axis, or a centroidal Voronoi tessellation whose
// centroids are Lloyd's k-means of uniform samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include "algorithms/archive_grid.hpp"
#include "algorithms/cvt_grid.hpp"
#include "algorithms/grid_archive.hpp"
#include "algorithms/map_elites.hpp"
#include "algorithms/bindings/algorithm_binding.hpp"
#include "engine/bd_grid.hpp"
#include "engine/random.hpp"
#include "support/recording_task.hpp"
#include "support/toy_task.hpp"

namespace serene {
namespace {

ProblemInfo box(std::vector<double> lower, std::vector<double> upper, std::size_t genome_size = 2) {
  ProblemInfo problem;
  problem.genome_size = genome_size;
  problem.bd_lower = std::move(lower);
  problem.bd_upper = std::move(upper);
  return problem;
}

MapElitesSettings cvt(int centroids) {
  MapElitesSettings settings;
  settings.grid = GridKind::cvt;
  settings.centroids = centroids;
  return settings;
}

double squared_distance(const double* a, const double* b, std::size_t dims) {
  double sum = 0;
  for (std::size_t d = 0; d < dims; ++d) sum += (a[d] - b[d]) * (a[d] - b[d]);
  return sum;
}

// How evenly `count` uniform points of the box fall among the given centres
// (each point to its nearest): the coefficient of variation of the counts.
double spread_of_cell_counts(const ProblemInfo& problem, const std::vector<double>& centres, std::size_t count) {
  const std::size_t dims = problem.bd_dims(), cells = centres.size() / dims;
  std::vector<double> counts(cells, 0.0);
  Random random(7);
  std::vector<double> point(dims);
  for (std::size_t p = 0; p < count; ++p) {
    for (std::size_t d = 0; d < dims; ++d)
      point[d] = problem.bd_lower[d] + (problem.bd_upper[d] - problem.bd_lower[d]) * random.uniform();
    std::size_t best = 0;
    for (std::size_t c = 1; c < cells; ++c)
      if (squared_distance(point.data(), &centres[c * dims], dims) <
          squared_distance(point.data(), &centres[best * dims], dims))
        best = c;
    ++counts[best];
  }
  double mean = 0, variance = 0;
  for (double c : counts) mean += c / cells;
  for (double c : counts) variance += (c - mean) * (c - mean) / cells;
  return std::sqrt(variance) / mean;
}

TEST(RegularGrid, CellsPerAxisAsAsked) {
  MapElitesSettings settings;
  settings.cells = 10;
  const ProblemInfo square = box({0, 0}, {1, 1});
  const std::unique_ptr<const ArchiveGrid> grid = make_archive_grid(square, settings);
  EXPECT_EQ(grid->cell_count(), 100u);
  const double a[2] = {0.05, 0.05}, b[2] = {0.15, 0.05}, c[2] = {0.05, 0.15}, d[2] = {0.99, 0.99};
  EXPECT_EQ(grid->cell_of(a), 0u);
  EXPECT_EQ(grid->cell_of(b), 10u);  // the first axis varies slowest
  EXPECT_EQ(grid->cell_of(c), 1u);
  EXPECT_EQ(grid->cell_of(d), 99u);
  // 0: the measures' own grid, 50 x 50 in 2-D and 13^3 in 3-D.
  EXPECT_EQ(make_archive_grid(square, MapElitesSettings{})->cell_count(), 2500u);
  EXPECT_EQ(make_archive_grid(box({0, 0, 0}, {1, 1, 1}), MapElitesSettings{})->cell_count(), 2197u);
}

TEST(RegularGrid, SettingsThatCannotHoldAreRefusedByFlag) {
  const ProblemInfo square = box({0, 0}, {1, 1});
  MapElitesSettings settings;
  settings.cells = 5000;  // 25 million cells
  EXPECT_THROW(checked_archive_cells(square, settings, 2), std::invalid_argument);
  settings.cells = 4096;  // 16.8 million cells fit the bound, but not 10^6 genes each in memory
  EXPECT_EQ(checked_archive_cells(square, settings, 2), std::size_t{4096} * 4096);
  EXPECT_THROW(checked_archive_cells(square, settings, 1000000), std::invalid_argument);
  settings = MapElitesSettings{};
  settings.centroids = 100;  // without --grid cvt
  EXPECT_THROW(checked_archive_cells(square, settings, 2), std::invalid_argument);
  settings = cvt(100);
  EXPECT_EQ(checked_archive_cells(square, settings, 2), 100u);
  settings.cells = 10;  // with --grid cvt
  EXPECT_THROW(checked_archive_cells(square, settings, 2), std::invalid_argument);
}

TEST(CvtGrid, CentroidsLieInTheBoundsAndAreTheSameForEveryRun) {
  const ProblemInfo wide = box({-2, 10}, {3, 11});
  const std::vector<double> centroids = cvt_centroids(wide, 200);
  ASSERT_EQ(centroids.size(), 400u);
  for (std::size_t c = 0; c < 200; ++c) {
    EXPECT_GE(centroids[2 * c], -2);
    EXPECT_LE(centroids[2 * c], 3);
    EXPECT_GE(centroids[2 * c + 1], 10);
    EXPECT_LE(centroids[2 * c + 1], 11);
  }
  EXPECT_EQ(cvt_centroids(wide, 200), centroids);  // bit for bit: a fixed seed of its own
  EXPECT_EQ(std::set<double>(centroids.begin(), centroids.end()).size(), centroids.size());
}

TEST(CvtGrid, LloydsCellsAreFarMoreEvenThanRandomCentres) {
  // A CVT's cells have about equal volume; random centres' do not. Lloyd's
  // iterations start from uniform samples, so without them the spread of the
  // cells' shares of uniform points would be that of random centres.
  for (const ProblemInfo& problem : {box({0, 0}, {1, 1}), box({0, 0, 0}, {2, 1, 1})}) {
    const std::size_t cells = 100, dims = problem.bd_dims();
    Random random(3);
    std::vector<double> random_centres(cells * dims);
    for (std::size_t c = 0; c < cells; ++c)
      for (std::size_t d = 0; d < dims; ++d)
        random_centres[c * dims + d] =
            problem.bd_lower[d] + (problem.bd_upper[d] - problem.bd_lower[d]) * random.uniform();
    const double cvt_spread = spread_of_cell_counts(problem, cvt_centroids(problem, cells), 100000);
    const double random_spread = spread_of_cell_counts(problem, random_centres, 100000);
    EXPECT_LT(cvt_spread, 0.5 * random_spread) << dims << "-D: CVT " << cvt_spread << ", random " << random_spread;
  }
}

TEST(CvtGrid, ABdsCellIsItsNearestCentroid) {
  const ProblemInfo problem = box({0, 0, 0}, {1, 2, 3});
  const CvtGrid grid(problem, 64);
  ASSERT_EQ(grid.cell_count(), 64u);
  Random random(11);
  for (int p = 0; p < 2000; ++p) {
    // Inside the bounds and a little outside them.
    const double bd[3] = {1.2 * random.uniform() - 0.1, 2.4 * random.uniform() - 0.2, 3.6 * random.uniform() - 0.3};
    std::size_t nearest = 0;
    for (std::size_t c = 1; c < 64; ++c)
      if (squared_distance(bd, &grid.centroids()[3 * c], 3) < squared_distance(bd, &grid.centroids()[3 * nearest], 3))
        nearest = c;
    EXPECT_EQ(grid.cell_of(bd), nearest);
  }
}

TEST(MapElites, OnACvtEachCentroidsCellHoldsItsBestPolicy) {
  using serene::testing::RecordingTask;
  using serene::testing::ToyTask;
  ToyTask toy(4, {{0.6, 0.6, 0.4}});
  RecordingTask task(toy);
  EvaluationBudget budget(task, 3000);
  MapElites me(settings_with_seed(4), cvt(150), 4);
  me.run(budget);
  const GridArchive& grid = me.grid();
  EXPECT_EQ(grid.cell_count(), 150u);
  const std::map<std::size_t, long> expected = serene::testing::expected_elites(task, grid.grid());
  ASSERT_EQ(grid.size(), expected.size());
  EXPECT_GT(grid.size(), 75u);  // the toy task's BDs reach most of the unit square
  for (const auto& [cell, evaluation] : expected) EXPECT_EQ(grid.cells().evaluation[cell], evaluation);
}

}  // namespace
}  // namespace serene
