#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "engine/network.hpp"

namespace serene {
namespace {

double hand_activation(double z) { return std::tanh(z / 2); }

TEST(NetworkShape, GenomeSizesOfTheFourTasks) {
  EXPECT_EQ((NetworkShape{6, 5, 3, 2}.genome_size()), 94u);    // curling
  EXPECT_EQ((NetworkShape{5, 5, 2, 2}.genome_size()), 63u);    // hardmaze
  EXPECT_EQ((NetworkShape{20, 5, 2, 20}.genome_size()), 228u); // redarm
  EXPECT_EQ((NetworkShape{29, 10, 3, 8}.genome_size()), 574u); // antmaze
  EXPECT_EQ(Controller(NetworkShape{29, 10, 3, 8}).genome_size(), 574u);
}

TEST(Controller, MatchesAHandComputedNetwork) {
  // 2 inputs, one hidden layer of 2, 1 output: W0 row-major, b0, W1, b1.
  const std::vector<double> genome{1, 2, 3, 4, 0.5, 0.25, -1, -0.1};
  const Controller controller(NetworkShape{2, 2, 1, 1});
  ASSERT_EQ(controller.genome_size(), genome.size());
  const double x[2] = {0.2, -0.3};
  const double h0 = hand_activation(0.2 * 1 + -0.3 * 3 + 0.5);  // column 0 of W0
  const double h1 = hand_activation(0.2 * 2 + -0.3 * 4 + 0.5);
  const double expected = hand_activation(0.25 * h0 - 1 * h1 - 0.1);
  double y = 0;
  std::vector<double> scratch(controller.scratch_size());
  controller.forward(genome.data(), x, &y, scratch.data());
  EXPECT_NEAR(y, expected, 1e-15);
}

TEST(Controller, ActivatesTheOutputLayerToo) {
  // Huge weights saturate every layer: outputs stay strictly inside (-1, 1)
  // and reach its ends only because the last layer is squashed as well.
  const Controller controller(NetworkShape{1, 1, 1, 2});
  const std::vector<double> genome{1, 0, 100, -100, 0};
  const double x = 1;
  double y[2];
  std::vector<double> scratch(controller.scratch_size());
  controller.forward(genome.data(), &x, y, scratch.data());
  EXPECT_NEAR(y[0], hand_activation(100 * hand_activation(1)), 1e-15);
  EXPECT_NEAR(y[1], -y[0], 1e-15);
}

TEST(Controller, SumsFromZeroInInputOrderThenAddsTheBias) {
  // ((0 + 1e16) + 1) - 1e16 = 0, while starting from the bias gives 1.
  const Controller controller(NetworkShape{2, 1, 1, 1});
  const std::vector<double> genome{1e16, 1.0, -1e16, 1.0, 0.0};
  const double x[2] = {1, 1};
  double y = 0;
  std::vector<double> scratch(controller.scratch_size());
  controller.forward(genome.data(), x, &y, scratch.data());
  EXPECT_EQ(y, hand_activation(hand_activation(0.0)));
  EXPECT_EQ(bipolar_sigmoid(0.0), 0.0);
}

TEST(Controller, ABatchGivesEachIndividualExactlyItsOwnForward) {
  // Genomes in a padded matrix (stride > genome size), observations and
  // actions row after row: each individual's actions equal, bit for bit,
  // the single forward of its own genome on its own observation.
  const Controller controller(NetworkShape{6, 5, 3, 2});
  const std::size_t count = 7, stride = controller.genome_size() + 3;
  std::mt19937_64 rng(4);
  std::normal_distribution<double> gene(0.0, 1.0);
  std::vector<double> genomes(count * stride), observations(count * 6);
  for (double& g : genomes) g = gene(rng);
  for (double& o : observations) o = gene(rng);
  std::vector<double> actions(count * 2), batch_scratch(controller.batch_scratch_size(count));
  controller.forward_batch(genomes.data(), stride, count, observations.data(), actions.data(), batch_scratch.data());
  std::vector<double> scratch(controller.scratch_size());
  for (std::size_t t = 0; t < count; ++t) {
    double alone[2];
    controller.forward(&genomes[t * stride], &observations[t * 6], alone, scratch.data());
    EXPECT_EQ(actions[2 * t], alone[0]) << "individual " << t;
    EXPECT_EQ(actions[2 * t + 1], alone[1]) << "individual " << t;
  }
  // Distinct individuals really differ, so a mix-up could not go unseen.
  EXPECT_NE(actions[0], actions[2]);
}

}  // namespace
}  // namespace serene
