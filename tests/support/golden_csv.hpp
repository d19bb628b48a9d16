#pragma once
// Golden files of the original simulators, read by column name.
#include <map>
#include <string>
#include <vector>

#include "engine/genome_matrix.hpp"

namespace serene::testing {

struct GoldenTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::size_t column(const std::string& name) const;
  double number(std::size_t row, const std::string& name) const;
  const std::string& text(std::size_t row, const std::string& name) const;
  // Columns g0..g<n-1> of every row, as a genome matrix.
  GenomeMatrix genomes() const;
};

GoldenTable read_golden(const std::string& file_name);  // from tests/data

// A genome file's text for `genomes`: one exact row each, no header.
std::string genome_rows_text(const GenomeMatrix& genomes);

}  // namespace serene::testing
