#pragma once
// The policy network of every task (docs/spec.md §1): fully connected layers
// [inputs, hidden..., outputs], each layer a row-major (in x out) weight
// matrix followed by ONE scalar bias, activation 2/(1+e^-z) - 1 everywhere.
#include <cstddef>
#include <vector>

#include "engine/math_mode.hpp"

namespace serene {

struct NetworkShape {
  int inputs = 0;
  int hidden_width = 0;
  int hidden_layers = 0;
  int outputs = 0;

  // in*h + 1 + (h*h + 1)*(L-1) + h*out + 1
  std::size_t genome_size() const;
  // Widest layer, for sizing the scratch buffer of forward().
  int max_width() const;
};

// Constant part of the controller, shared read-only by all threads. Each
// individual's parameters are a row of a genome matrix.
class Controller {
 public:
  // `math`: the exp of the activations (engine/math_mode.hpp).
  explicit Controller(const NetworkShape& shape, MathMode math = MathMode::exact);

  const NetworkShape& shape() const { return shape_; }
  std::size_t genome_size() const { return genome_size_; }
  // Doubles of scratch that forward() needs, and forward_batch() for `count` individuals.
  std::size_t scratch_size() const { return batch_scratch_size(1); }
  std::size_t batch_scratch_size(std::size_t count) const {
    return 2 * count * static_cast<std::size_t>(shape_.max_width());
  }

  // actions[0..outputs) = network(genome, observation). The per-output sum
  // runs acc = 0; acc += x[i]*W[i][j] for i in order, then + bias, in double
  // (the order the golden data requires).
  void forward(const double* genome, const double* observation, double* actions,
               double* scratch) const;
  // forward() for `count` individuals at once, bit for bit the same: genome t
  // at genomes + t * genome_stride, observations and actions row after row.
  // A layer's sums for all of them come first, then their activations: the
  // exp calls no longer wait on each other, which is most of the gain.
  void forward_batch(const double* genomes, std::size_t genome_stride, std::size_t count,
                     const double* observations, double* actions, double* scratch) const;

  // One layer's sums x W + b for a batch (see forward_batch's arguments).
  using LayerSums = void (*)(int in, int out, const double* genomes, std::size_t genome_stride, std::size_t offset,
                             std::size_t count, const double* x, double* y);

 private:
  struct Layer {
    int in;
    int out;
    std::size_t offset;  // first weight of the layer in the genome
    LayerSums sums;      // a kernel for this shape, or the general loop
  };
  NetworkShape shape_;
  MathMode math_;
  std::size_t genome_size_;
  std::vector<Layer> layers_;
};

// 2/(1+e^-z) - 1, i.e. tanh(z/2), with the C library's exp or (FastMath) ours.
template <class Math = ExactMath>
double bipolar_sigmoid(double z) {
  return 2.0 / (1.0 + Math::exp(-z)) - 1.0;
}

}  // namespace serene
