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

// docs/spec.md §1 written out literally, layer by layer.
std::vector<double> spec_forward(const NetworkShape& shape, const double* genome, std::vector<double> x,
                                 bool sum_from_bias = false) {
  std::vector<int> widths{shape.inputs};
  widths.insert(widths.end(), shape.hidden_layers, shape.hidden_width);
  widths.push_back(shape.outputs);
  for (std::size_t l = 0; l + 1 < widths.size(); ++l) {
    const int in = widths[l], out = widths[l + 1];
    const double* w = genome;
    const double bias = w[in * out];
    std::vector<double> y(out);
    for (int j = 0; j < out; ++j) {
      double acc = sum_from_bias ? bias : 0.0;
      for (int i = 0; i < in; ++i) acc += x[i] * w[i * out + j];
      const double z = sum_from_bias ? acc : acc + bias;
      y[j] = 2 / (1 + std::exp(-z)) - 1;
    }
    genome += in * out + 1;
    x = y;
  }
  return x;
}

TEST(Controller, EveryTasksNetworkSumsExactlyAsSpecified) {
  // The four tasks' shapes run through kernels unrolled for them, the last
  // shape here through the general loop; each must give docs/spec.md §1's sums bit
  // for bit. Genes spread over many magnitudes make any other summation
  // order round differently (checked below).
  const NetworkShape shapes[] = {{6, 5, 3, 2}, {5, 5, 2, 2}, {20, 5, 2, 20}, {29, 10, 3, 8}, {3, 4, 2, 3}};
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gene(0.0, 1.0);
  std::uniform_int_distribution<int> magnitude(-8, 1);
  for (const NetworkShape& shape : shapes) {
    const Controller controller(shape);
    const std::size_t count = 16, stride = controller.genome_size();
    std::vector<double> genomes(count * stride), observations(count * shape.inputs);
    for (double& g : genomes) g = gene(rng) * std::ldexp(1.0, magnitude(rng));
    for (double& o : observations) o = gene(rng) * std::ldexp(1.0, magnitude(rng));
    std::vector<double> actions(count * shape.outputs), scratch(controller.batch_scratch_size(count));
    controller.forward_batch(genomes.data(), stride, count, observations.data(), actions.data(), scratch.data());
    int reordered_differs = 0;
    for (std::size_t t = 0; t < count; ++t) {
      const std::vector<double> x(&observations[t * shape.inputs], &observations[(t + 1) * shape.inputs]);
      const std::vector<double> expected = spec_forward(shape, &genomes[t * stride], x);
      const std::vector<double> from_bias = spec_forward(shape, &genomes[t * stride], x, true);
      for (int j = 0; j < shape.outputs; ++j) {
        EXPECT_EQ(actions[t * shape.outputs + j], expected[j]) << "inputs " << shape.inputs << ", output " << j;
        reordered_differs += from_bias[j] != expected[j];
      }
    }
    EXPECT_GT(reordered_differs, 0) << "inputs " << shape.inputs << ": the data cannot tell summation orders apart";
  }
}

}  // namespace
}  // namespace serene
