#include "engine/episode_runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "support/thread_identity.hpp"

namespace serene {
namespace {

constexpr NetworkShape kShape{1, 3, 1, 1};
constexpr int kSteps = 12;

// A toy physics: each individual a point on a line, observed at its position,
// moved by its action; a negative action settles it where it lands. It counts
// the steps it is given after settling, which the runner must never do.
class LineBatch {
 public:
  explicit LineBatch(std::size_t count) : position_(count), steps_(count), settled_(count), late_steps_(count) {}
  std::size_t size() const { return position_.size(); }
  void reset() {
    for (std::size_t i = 0; i < size(); ++i) position_[i] = steps_[i] = settled_[i] = late_steps_[i] = 0;
  }
  void observe(std::size_t i, double* observation) const { observation[0] = position_[i]; }
  void step(std::size_t i, const double* actions) {
    if (settled_[i]) ++late_steps_[i];
    position_[i] += actions[0];
    ++steps_[i];
    if (actions[0] < 0) settled_[i] = 1;
  }
  bool settled(std::size_t i) const { return settled_[i] != 0; }

  double position(std::size_t i) const { return position_[i]; }
  int steps(std::size_t i) const { return steps_[i]; }
  int late_steps(std::size_t i) const { return late_steps_[i]; }

 private:
  std::vector<double> position_;
  std::vector<int> steps_, settled_, late_steps_;
};

struct LineEpisode {
  double position = 0;
  int steps = 0;
};

// The same episode, one individual alone, the controller called directly.
LineEpisode alone(const Controller& controller, const double* genome) {
  std::vector<double> scratch(controller.scratch_size());
  LineEpisode episode;
  for (int step = 0; step < kSteps; ++step) {
    double action;
    controller.forward(genome, &episode.position, &action, scratch.data());
    episode.position += action;
    ++episode.steps;
    if (action < 0) break;
  }
  return episode;
}

EpisodeRunner<LineBatch> line_runner(std::size_t tile_size, int threads, BatchHome home,
                                     std::atomic<int>* made = nullptr) {
  return EpisodeRunner<LineBatch>(kShape, {"line", kSteps, threads, tile_size, home}, [made](std::size_t count) {
    if (made) ++*made;
    return std::make_unique<LineBatch>(count);
  });
}

// bd: the final position and the steps taken; final state: the late steps.
void run_lines(EpisodeRunner<LineBatch>& runner, const GenomeMatrix& genomes, Evaluations& out) {
  runner.run(genomes, 1, out, [&](const LineBatch& lines, std::size_t k, std::size_t row) {
    const double position = lines.position(k);
    runner.check_finite("position", row, &position, 1);
    out.record(row, position, lines.steps(k), RewardOutcome{0.0, -1});
    out.state(row)[0] = lines.late_steps(k);
  });
}

TEST(EpisodeRunner, EveryTileSplitAndThreadCountGivesTheEpisodesOfEachIndividualAlone) {
  const GenomeMatrix genomes = testing::normal_genomes(21, kShape.genome_size(), 5);
  const Controller controller(kShape);
  int settled_early = 0, ran_through = 0;
  for (std::size_t row = 0; row < genomes.rows(); ++row) {
    const int steps = alone(controller, genomes.row(row)).steps;
    settled_early += steps < kSteps;
    ran_through += steps == kSteps;
  }
  // Both kinds in the batch, so that the moving ones get repacked.
  ASSERT_GT(settled_early, 2);
  ASSERT_GT(ran_through, 2);
  for (BatchHome home : {BatchHome::per_tile, BatchHome::per_thread}) {
    for (std::size_t tile_size : {1u, 3u, 8u, 32u}) {
      for (int threads : {1, 2}) {
        SCOPED_TRACE("tile " + std::to_string(tile_size) + ", threads " + std::to_string(threads));
        EpisodeRunner<LineBatch> runner = line_runner(tile_size, threads, home);
        Evaluations out;
        run_lines(runner, genomes, out);
        ASSERT_EQ(out.size(), genomes.rows());
        for (std::size_t row = 0; row < genomes.rows(); ++row) {
          const LineEpisode expected = alone(controller, genomes.row(row));
          EXPECT_EQ(out.bd[2 * row], expected.position) << "row " << row;
          EXPECT_EQ(out.bd[2 * row + 1], expected.steps) << "row " << row;
          EXPECT_EQ(out.final_state[row], 0) << "row " << row << " was stepped after settling";
        }
      }
    }
  }
}

TEST(EpisodeRunner, KeepsItsBatchesPerTileOrPerThreadAndResetsThemForEachEpisode) {
  const GenomeMatrix genomes = testing::normal_genomes(10, kShape.genome_size(), 6);
  for (BatchHome home : {BatchHome::per_tile, BatchHome::per_thread}) {
    std::atomic<int> made{0};
    EpisodeRunner<LineBatch> runner = line_runner(home == BatchHome::per_tile ? 4 : 1, 2, home, &made);
    Evaluations first, second;
    run_lines(runner, genomes, first);
    run_lines(runner, genomes, second);
    // Per tile: three tiles of 4, 4 and 2. Per thread: at most one each.
    if (home == BatchHome::per_tile)
      EXPECT_EQ(made.load(), 3);
    else
      EXPECT_LE(made.load(), 2);
    EXPECT_EQ(first.bd, second.bd);
  }
}

TEST(EpisodeRunner, RejectsBadInputWithTheTasksName) {
  EXPECT_THROW(EpisodeRunner<LineBatch>(kShape, {"line", 0, 1, 4}, nullptr), std::invalid_argument);
  EpisodeRunner<LineBatch> runner = line_runner(4, 2, BatchHome::per_tile);
  Evaluations out;
  try {
    run_lines(runner, GenomeMatrix(3, kShape.genome_size() - 1), out);
    ADD_FAILURE() << "a genome of the wrong size was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "line genomes need " + std::to_string(kShape.genome_size()) + " genes, got " +
                  std::to_string(kShape.genome_size() - 1));
  }
  GenomeMatrix genomes = testing::normal_genomes(9, kShape.genome_size(), 7);
  genomes.row(6)[0] = std::numeric_limits<double>::quiet_NaN();
  try {
    run_lines(runner, genomes, out);
    ADD_FAILURE() << "a non-finite gene was run";
  } catch (const std::runtime_error& error) {
    // Stopped at its first action, before the physics could take it.
    EXPECT_EQ(std::string(error.what()), "line: non-finite action for genome 6");
  }
}

}  // namespace
}  // namespace serene
