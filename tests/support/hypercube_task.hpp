#pragma once
// A cheap analytic task of any BD dimension d, for the N-dimensional tests:
// the BD is the first d genes squashed into [0, 1]^d, (tanh(g) + 1)/2, and
// reward areas are spheres that pay (R - distance)/R, the first that holds
// the BD winning (the paper tasks' rule, in d dimensions).
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

#include "engine/evaluation.hpp"

namespace serene::testing {

struct RewardSphere {
  std::vector<double> centre;  // d values
  double radius;
};

class HypercubeTask : public BatchEvaluator {
 public:
  HypercubeTask(std::size_t bd_dims, std::size_t genome_size, std::vector<RewardSphere> spheres)
      : spheres_(std::move(spheres)) {
    if (genome_size < bd_dims) throw std::invalid_argument("the BD needs a gene per dimension");
    problem_.genome_size = genome_size;
    problem_.bd_lower.assign(bd_dims, 0.0);
    problem_.bd_upper.assign(bd_dims, 1.0);
    problem_.reward_areas = static_cast<int>(spheres_.size());
  }
  // One sphere of radius 0.2 sqrt(d) around (0.7, ..., 0.7): random genomes
  // reach it now and then in every dimension.
  HypercubeTask(std::size_t bd_dims, std::size_t genome_size)
      : HypercubeTask(bd_dims, genome_size,
                      {{std::vector<double>(bd_dims, 0.7), 0.2 * std::sqrt(static_cast<double>(bd_dims))}}) {}

  const ProblemInfo& problem() const override { return problem_; }
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override {
    const std::size_t dims = problem_.bd_dims();
    out.bd_dims = dims;
    out.resize(genomes.rows(), 0);
    for (std::size_t i = 0; i < genomes.rows(); ++i) {
      double* bd = out.bd_of(i);
      for (std::size_t d = 0; d < dims; ++d) bd[d] = (std::tanh(genomes.row(i)[d]) + 1) / 2;
      out.reward[i] = 0.0;
      out.area[i] = -1;
      for (std::size_t s = 0; s < spheres_.size(); ++s) {
        double squared = 0.0;
        for (std::size_t d = 0; d < dims; ++d) squared += (bd[d] - spheres_[s].centre[d]) * (bd[d] - spheres_[s].centre[d]);
        const double distance = std::sqrt(squared);
        if (distance <= spheres_[s].radius) {
          out.reward[i] = (spheres_[s].radius - distance) / spheres_[s].radius;
          out.area[i] = static_cast<int>(s);
          break;
        }
      }
    }
  }

 private:
  ProblemInfo problem_;
  std::vector<RewardSphere> spheres_;
};

}  // namespace serene::testing
