// Behaviour descriptors of any dimension d (docs/architecture.md): novelty,
// the coverage grid, every algorithm, the output files and the checkpoint
// run on a task whose BD has d = 1, 2, 3 or 8 dimensions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/novelty.hpp"
#include "algorithms/serene.hpp"
#include "engine/bd_columns.hpp"
#include "engine/bd_grid.hpp"
#include "engine/random.hpp"
#include "experiment/checkpoint/checkpoint_file.hpp"
#include "experiment/metrics/run_metrics.hpp"
#include "experiment/output/run_files.hpp"
#include "support/hypercube_task.hpp"
#include "support/metered_budget.hpp"

namespace serene {
namespace {

using serene::testing::HypercubeTask;
using serene::testing::MeteredBudget;

class AnyDimension : public ::testing::TestWithParam<std::size_t> {
 protected:
  std::size_t dims() const { return GetParam(); }
  // `count` points uniform in [0, 1]^d, some of them repeated.
  std::vector<double> random_points(std::size_t count, std::uint64_t seed) const {
    Random random(seed);
    std::vector<double> points;
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t d = 0; d < dims(); ++d)
        points.push_back(i % 10 == 9 ? points[(i - 1) * dims() + d] : random.uniform());
    return points;
  }
};

INSTANTIATE_TEST_SUITE_P(Dims, AnyDimension, ::testing::Values(1, 2, 3, 8),
                         [](const ::testing::TestParamInfo<std::size_t>& info) {
                           return "d" + std::to_string(info.param);
                         });

// Mean Euclidean distance to the k nearest of `others`, computed plainly.
double mean_knn_distance(const std::vector<std::vector<double>>& others, const std::vector<double>& point, int k) {
  std::vector<double> distances;
  for (const std::vector<double>& other : others) {
    double squared = 0;
    for (std::size_t d = 0; d < point.size(); ++d) squared += (other[d] - point[d]) * (other[d] - point[d]);
    distances.push_back(std::sqrt(squared));
  }
  std::sort(distances.begin(), distances.end());
  const std::size_t used = std::min<std::size_t>(k, distances.size());
  double sum = 0;
  for (std::size_t i = 0; i < used; ++i) sum += distances[i];
  return used ? sum / used : 0.0;
}

TEST_P(AnyDimension, NoveltyIsTheMeanDistanceToTheKNearest) {
  const std::size_t count = 200, d = dims();
  const std::vector<double> bds = random_points(count, 11 + d);
  const NoveltyIndex index(bds.data(), count, d);
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < count; ++i) rows.emplace_back(bds.begin() + i * d, bds.begin() + (i + 1) * d);
  for (std::size_t i = 0; i < count; ++i) {
    std::vector<std::vector<double>> others = rows;
    others.erase(others.begin() + i);
    EXPECT_NEAR(index.of_member(i), mean_knn_distance(others, rows[i], kNoveltyNeighbours), 1e-12) << "member " << i;
    ASSERT_EQ(index.of_member(i), brute_force_novelty_of_member(bds.data(), count, d, i)) << "member " << i;
  }
  const std::vector<double> queries = random_points(50, 99 + d);
  for (std::size_t q = 0; q < 50; ++q) {
    const double* point = &queries[q * d];
    const std::vector<double> as_row(point, point + d);
    EXPECT_NEAR(index.of_point(point), mean_knn_distance(rows, as_row, kNoveltyNeighbours), 1e-12);
    ASSERT_EQ(index.of_point(point), brute_force_novelty_of_point(bds.data(), count, d, point));
    ASSERT_EQ(index.of_point_dropping_nearest(point),
              brute_force_novelty_of_point_dropping_nearest(bds.data(), count, d, point));
  }
}

TEST_P(AnyDimension, GridKeepsAboutTheTwoDimensionalCellCount) {
  const std::size_t n = grid_cells_per_axis(dims());
  const auto power = [&](std::size_t base) {
    double cells = 1;
    for (std::size_t d = 0; d < dims(); ++d) cells *= static_cast<double>(base);
    return cells;
  };
  const double budget = static_cast<double>(kGridCells) * kGridCells;
  EXPECT_GE(n, 2u);
  EXPECT_TRUE(power(n) <= budget || n == 2) << n;
  EXPECT_GT(power(n + 1), budget) << n;
  HypercubeTask task(dims(), dims());
  EXPECT_EQ(static_cast<double>(BdGrid(task.problem()).cell_count()), power(n));
}

TEST_P(AnyDimension, CellsAreRowMajorAndCoverageCountsThem) {
  HypercubeTask task(dims(), dims());
  const BdGrid grid(task.problem());
  const std::size_t n = static_cast<std::size_t>(grid.cells_per_axis());
  Random random(dims());
  PolicySet policies(dims());
  policies.outcomes.bd_dims = dims();
  std::set<std::size_t> expected;
  for (int p = 0; p < 60; ++p) {
    // The centre of a random cell, or a point outside the box on every axis
    // (it belongs to the nearest edge cell).
    std::size_t cell = 0;
    for (std::size_t d = 0; d < dims(); ++d) {
      const std::size_t index = random.below(n);
      double value = (index + 0.5) / n;
      if (p % 4 == 3 && index == 0) value = -0.5;
      if (p % 4 == 3 && index == n - 1) value = 1.5;
      policies.outcomes.bd.push_back(value);
      cell = cell * n + index;
    }
    ASSERT_EQ(grid.cell_of(policies.bd(p)), cell) << "point " << p;
    expected.insert(cell);
    policies.evaluation.push_back(p);
  }
  const std::vector<long> counts = cell_counts(grid, policies);
  EXPECT_EQ(counts.size(), grid.cell_count());
  long total = 0;
  for (std::size_t cell = 0; cell < counts.size(); ++cell) {
    EXPECT_EQ(counts[cell] > 0, expected.count(cell) == 1) << "cell " << cell;
    total += counts[cell];
  }
  EXPECT_EQ(total, 60);
  EXPECT_DOUBLE_EQ(coverage(counts), static_cast<double>(expected.size()) / grid.cell_count());
}

// BD values in the box, and the BD the task gives the policy's genome.
void expect_true_bds(const PolicySet& archive, HypercubeTask& task, const std::string& what) {
  ASSERT_GT(archive.size(), 0u) << what;
  ASSERT_EQ(archive.bd_dims(), task.problem().bd_dims()) << what;
  Evaluations again;
  task.evaluate(archive.genomes, again);
  EXPECT_EQ(again.bd, archive.outcomes.bd) << what;
  for (double value : archive.outcomes.bd) {
    EXPECT_GE(value, 0.0) << what;
    EXPECT_LE(value, 1.0) << what;
  }
}

TEST_P(AnyDimension, EveryAlgorithmRunsAndFillsItsArchives) {
  for (const std::string& name : algorithm_names()) {
    HypercubeTask task(dims(), dims() + 4);
    MeteredBudget metered(task, 3000);
    std::unique_ptr<Algorithm> algorithm =
        find_algorithm(name).make(settings_with_seed(3), PluginSettings{}, task.problem().genome_size);
    algorithm->run(metered.budget);
    metered.log.finish();
    EXPECT_EQ(metered.budget.used(), 3000) << name;
    for (const NamedArchive& archive : algorithm->archives()) {
      expect_true_bds(*archive.policies, task, name + " " + archive.name);
      // One elite per cell of the d-dimensional grid.
      if (archive.name == "elite_archive") {
        const BdGrid grid(task.problem());
        std::set<std::size_t> cells;
        for (std::size_t i = 0; i < archive.policies->size(); ++i) cells.insert(grid.cell_of(archive.policies->bd(i)));
        EXPECT_EQ(cells.size(), archive.policies->size()) << name;
      }
    }
    const MetricsRow last = metered.log.rows().back();
    EXPECT_GT(last.coverage, 0.0) << name;
    EXPECT_LE(last.coverage, 1.0) << name;
    EXPECT_GT(last.evals_area[0], 0) << name << ": the reward sphere was never reached";
  }
}

TEST_P(AnyDimension, SereneLogsTheAncestorsBd) {
  HypercubeTask task(dims(), dims() + 4);
  EvaluationBudget budget(task, 3000);
  Serene serene(settings_with_seed(4), SereneSettings{}, task.problem().genome_size);
  serene.run(budget);
  const NamedTable table = serene.tables().at(0);
  ASSERT_FALSE(table.rows.empty());
  const std::vector<std::string> bd_columns(table.columns.begin() + 2, table.columns.begin() + 2 + dims());
  EXPECT_EQ(bd_columns, bd_column_names(dims(), "ancestor_"));
  EXPECT_EQ(table.columns[2 + dims()], "ancestor_reward");
  for (const std::vector<TableCell>& row : table.rows) EXPECT_EQ(row.size(), table.columns.size());
}

TEST_P(AnyDimension, FilesHaveOneBdColumnPerDimension) {
  HypercubeTask task(dims(), dims());
  PolicySet policies(dims());
  policies.genomes.resize(3, dims());
  for (std::size_t g = 0; g < 3 * dims(); ++g) policies.genomes.data()[g] = 0.1 * g;
  task.evaluate(policies.genomes, policies.outcomes);
  policies.evaluation = {0, 1, 2};
  std::string bd_header;
  for (const std::string& name : bd_column_names(dims())) bd_header += name + ",";
  std::istringstream csv(policies_csv(policies));
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  std::string genome_header;
  for (std::size_t g = 0; g < dims(); ++g) genome_header += "g" + std::to_string(g) + ",";
  EXPECT_EQ(header, genome_header + bd_header + "reward,area,evaluation");
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(header.begin(), header.end(), ','));
  std::istringstream replay(replay_csv_header(dims(), {}) + replay_csv_rows(policies.outcomes));
  std::getline(replay, header);
  EXPECT_EQ(header, bd_header + "reward,area");
}

TEST(BdColumns, TwoDimensionsKeepThePaperTasksNames) {
  EXPECT_EQ(bd_column_names(2), (std::vector<std::string>{"bd_x", "bd_y"}));
  EXPECT_EQ(bd_column_names(3, "ancestor_"),
            (std::vector<std::string>{"ancestor_bd0", "ancestor_bd1", "ancestor_bd2"}));
}

TEST_P(AnyDimension, CheckpointsRoundTripTheBds) {
  HypercubeTask task(dims(), dims());
  Checkpoint checkpoint;
  checkpoint.task = "hypercube";
  for (std::size_t b = 0; b < 3; ++b) {
    GenomeMatrix genomes(4 + b, dims());
    for (std::size_t g = 0; g < genomes.rows() * dims(); ++g) genomes.data()[g] = std::sin(1.0 + g + 10.0 * b);
    Evaluations outcomes;
    task.evaluate(genomes, outcomes);
    checkpoint.journal.append(hash_genomes(genomes), outcomes);
  }
  const std::string bytes = encode_checkpoint(checkpoint);
  const Checkpoint read = decode_checkpoint(bytes, dims());
  EXPECT_TRUE(read.journal == checkpoint.journal);
  EXPECT_EQ(read.journal.bd_dims(), dims());
  EXPECT_THROW(decode_checkpoint(bytes, dims() + 1), CheckpointError);
}

}  // namespace
}  // namespace serene
