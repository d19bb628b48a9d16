#include "engine/episode_runner.hpp"

#include <cmath>
#include <stdexcept>

namespace serene {

void check_episode_steps(int episode_steps) {
  if (episode_steps < 1) throw std::invalid_argument("episode steps must be positive");
}

void check_genome_size(const std::string& task, const GenomeMatrix& genomes, std::size_t genome_size) {
  if (genomes.genome_size() != genome_size)
    throw std::invalid_argument(task + " genomes need " + std::to_string(genome_size) + " genes, got " +
                                std::to_string(genomes.genome_size()));
}

void check_finite(const std::string& task, const char* what, std::size_t row, const double* values,
                  std::size_t count) {
  for (std::size_t k = 0; k < count; ++k)
    if (!std::isfinite(values[k]))
      throw NonFiniteValue(task, what, row);
}

}  // namespace serene
