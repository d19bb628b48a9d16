#pragma once
// Sampling and mutation of genomes; every gene stays in [-5, 5] (docs/spec.md §1).
#include <cstddef>

#include "engine/genome_matrix.hpp"
#include "engine/random.hpp"

namespace serene {

constexpr double kGeneLimit = 5.0;

// Every gene ~ N(0, 1), clipped.
void sample_genome(Random& random, double* genome, std::size_t size);
// child = clip(parent + sigma * N(0, I)).
void mutate_genome(Random& random, const double* parent, double* child, std::size_t size, double sigma);
// `count` children, `per_parent` from each parent row in order (child c from
// parent c / per_parent), each a sigma mutation; children is resized to count.
void mutate_parents(Random& random, const GenomeMatrix& parents, int per_parent, std::size_t count, double sigma,
                    GenomeMatrix& children);

}  // namespace serene
