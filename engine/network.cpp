#include "engine/network.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace serene {

namespace {

// A layer's sums for `count` individuals, y = x W + b, each output summed as
// acc = 0; acc += x[i] * W[i][j] in input order; + bias (docs/spec.md §1).
void layer_sums(int in, int out, const double* genomes, std::size_t genome_stride, std::size_t offset,
                std::size_t count, const double* x, double* y) {
  for (std::size_t t = 0; t < count; ++t) {
    const double* w = genomes + t * genome_stride + offset;
    const double bias = w[in * out];
    const double* xt = x + t * in;
    for (int j = 0; j < out; ++j) {
      double acc = 0.0;
      for (int i = 0; i < in; ++i) acc += xt[i] * w[i * out + j];
      y[t * out + j] = acc + bias;
    }
  }
}

// The same sums with the layer's shape known to the compiler: fully
// unrolled, one register accumulator per output, each still summed in input
// order. The loop overhead of the general version is most of its instructions.
template <int In, int Out>
void fixed_layer_sums(int, int, const double* genomes, std::size_t genome_stride, std::size_t offset,
                      std::size_t count, const double* x, double* y) {
  for (std::size_t t = 0; t < count; ++t) {
    const double* w = genomes + t * genome_stride + offset;
    const double* xt = x + t * In;
    double acc[Out];
#pragma GCC unroll 32
    for (int j = 0; j < Out; ++j) acc[j] = 0.0;
#pragma GCC unroll 32
    for (int i = 0; i < In; ++i) {
      const double xi = xt[i];
#pragma GCC unroll 32
      for (int j = 0; j < Out; ++j) acc[j] += xi * w[i * Out + j];
    }
    const double bias = w[In * Out];
#pragma GCC unroll 32
    for (int j = 0; j < Out; ++j) y[t * Out + j] = acc[j] + bias;
  }
}

// The layer shapes of the four tasks' networks (docs/spec.md §1 table).
struct FixedShape {
  int in, out;
  Controller::LayerSums sums;
};
constexpr FixedShape kFixedShapes[] = {
    {6, 5, fixed_layer_sums<6, 5>},    {5, 5, fixed_layer_sums<5, 5>},     {5, 2, fixed_layer_sums<5, 2>},
    {20, 5, fixed_layer_sums<20, 5>},  {5, 20, fixed_layer_sums<5, 20>},   {29, 10, fixed_layer_sums<29, 10>},
    {10, 10, fixed_layer_sums<10, 10>}, {10, 8, fixed_layer_sums<10, 8>},
};

Controller::LayerSums sums_for(int in, int out) {
  for (const FixedShape& shape : kFixedShapes)
    if (shape.in == in && shape.out == out) return shape.sums;
  return layer_sums;
}

// A layer's activations with the C library's exp, one call a value.
void activate_exact(double* y, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) y[k] = bipolar_sigmoid<ExactMath>(y[k]);
}

// With our inline exp (--math fast): the loop vectorises, whatever the count
// (omp simd: -O2's cost model would not take a loop that needs a remainder).
void activate_fast(double* y, std::size_t count) {
#pragma omp simd
  for (std::size_t k = 0; k < count; ++k) y[k] = bipolar_sigmoid<FastMath>(y[k]);
}

}  // namespace

std::size_t NetworkShape::genome_size() const {
  const std::size_t in = inputs, h = hidden_width, out = outputs, layers = hidden_layers;
  return in * h + 1 + (h * h + 1) * (layers - 1) + h * out + 1;
}

int NetworkShape::max_width() const { return std::max({inputs, hidden_width, outputs}); }

Controller::Controller(const NetworkShape& shape, MathMode math) : shape_(shape), math_(math) {
  if (shape.inputs < 1 || shape.hidden_width < 1 || shape.hidden_layers < 1 || shape.outputs < 1)
    throw std::invalid_argument("network shape needs at least one input, hidden layer and output");
  std::vector<int> widths{shape.inputs};
  widths.insert(widths.end(), shape.hidden_layers, shape.hidden_width);
  widths.push_back(shape.outputs);
  std::size_t offset = 0;
  for (std::size_t l = 0; l + 1 < widths.size(); ++l) {
    layers_.push_back({widths[l], widths[l + 1], offset, sums_for(widths[l], widths[l + 1])});
    offset += static_cast<std::size_t>(widths[l]) * widths[l + 1] + 1;
  }
  genome_size_ = offset;
}

void Controller::forward(const double* genome, const double* observation, double* actions,
                         double* scratch) const {
  forward_batch(genome, 0, 1, observation, actions, scratch);
}

void Controller::forward_batch(const double* genomes, std::size_t genome_stride, std::size_t count,
                               const double* observations, double* actions, double* scratch) const {
  const std::size_t width = static_cast<std::size_t>(shape_.max_width());
  double* buffers[2] = {scratch, scratch + count * width};
  const double* x = observations;
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const Layer& layer = layers_[l];
    double* y = (l + 1 == layers_.size()) ? actions : buffers[l % 2];
    layer.sums(layer.in, layer.out, genomes, genome_stride, layer.offset, count, x, y);
    if (math_ == MathMode::fast)
      activate_fast(y, count * layer.out);
    else
      activate_exact(y, count * layer.out);
    x = y;
  }
}

}  // namespace serene
