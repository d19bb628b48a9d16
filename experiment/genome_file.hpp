#pragma once
// Genomes to replay: one per row, genes only, an optional header row.
#include <string>

#include "engine/genome_matrix.hpp"

namespace serene {

// Throws std::runtime_error naming the file and line of the first bad row:
// wrong number of genes, a non-numeric or non-finite gene, or no genomes.
GenomeMatrix read_genome_file(const std::string& path, std::size_t genome_size);

}  // namespace serene
