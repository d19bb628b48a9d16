#include "experiment/genome_file.hpp"

#include <cmath>
#include <stdexcept>

#include "experiment/csv.hpp"

namespace serene {

GenomeMatrix read_genome_file(const std::string& path, std::size_t genome_size) {
  const std::vector<CsvRow> rows = read_csv(path);
  GenomeMatrix genomes(0, genome_size);
  std::vector<double> genes(genome_size);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const CsvRow& row = rows[r];
    const std::string where = path + ":" + std::to_string(row.line) + ": ";
    double value = 0.0;
    // A first row that is not numeric is the header.
    if (r == 0 && !row.fields.empty() && !parse_number(row.fields[0], value)) continue;
    if (row.fields.size() != genome_size)
      throw std::runtime_error(where + "expected " + std::to_string(genome_size) + " genes, found " +
                               std::to_string(row.fields.size()));
    for (std::size_t g = 0; g < genome_size; ++g) {
      if (!parse_number(row.fields[g], genes[g]))
        throw std::runtime_error(where + "gene " + std::to_string(g) + " is not a number: '" +
                                 row.fields[g] + "'");
      if (!std::isfinite(genes[g]))
        throw std::runtime_error(where + "gene " + std::to_string(g) + " is not finite: '" +
                                 row.fields[g] + "'");
    }
    genomes.append_row(genes.data());
  }
  if (genomes.rows() == 0) throw std::runtime_error(path + ": no genomes");
  return genomes;
}

}  // namespace serene
