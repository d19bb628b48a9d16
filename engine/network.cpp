#include "engine/network.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace serene {

std::size_t NetworkShape::genome_size() const {
  const std::size_t in = inputs, h = hidden_width, out = outputs, layers = hidden_layers;
  return in * h + 1 + (h * h + 1) * (layers - 1) + h * out + 1;
}

int NetworkShape::max_width() const { return std::max({inputs, hidden_width, outputs}); }

Controller::Controller(const NetworkShape& shape) : shape_(shape) {
  if (shape.inputs < 1 || shape.hidden_width < 1 || shape.hidden_layers < 1 || shape.outputs < 1)
    throw std::invalid_argument("network shape needs at least one input, hidden layer and output");
  std::vector<int> widths{shape.inputs};
  widths.insert(widths.end(), shape.hidden_layers, shape.hidden_width);
  widths.push_back(shape.outputs);
  std::size_t offset = 0;
  for (std::size_t l = 0; l + 1 < widths.size(); ++l) {
    layers_.push_back({widths[l], widths[l + 1], offset});
    offset += static_cast<std::size_t>(widths[l]) * widths[l + 1] + 1;
  }
  genome_size_ = offset;
}

double bipolar_sigmoid(double z) { return 2.0 / (1.0 + std::exp(-z)) - 1.0; }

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
    const std::size_t in = layer.in, out = layer.out;
    double* y = (l + 1 == layers_.size()) ? actions : buffers[l % 2];
    for (std::size_t t = 0; t < count; ++t) {
      const double* w = genomes + t * genome_stride + layer.offset;
      const double bias = w[in * out];
      const double* xt = x + t * in;
      // One register accumulator per output: acc = 0, += x[i] * W[i][j] in
      // input order, + bias (for these small layers faster than sweeping rows).
      for (std::size_t j = 0; j < out; ++j) {
        double acc = 0.0;
        for (std::size_t i = 0; i < in; ++i) acc += xt[i] * w[i * out + j];
        y[t * out + j] = acc + bias;
      }
    }
    for (std::size_t k = 0; k < count * out; ++k) y[k] = bipolar_sigmoid(y[k]);
    x = y;
  }
}

}  // namespace serene
