#include "experiment/genome_file.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "experiment/csv.hpp"

namespace serene {

namespace {

// A header names columns: no cell of it is a number (g0,g1,... or any other
// names). A row with a number in it is a genome, typos and all.
bool is_header(const CsvRow& row) {
  double value = 0.0;
  return std::none_of(row.fields.begin(), row.fields.end(),
                      [&](const std::string& cell) { return parse_number(cell, value); });
}

// Spreadsheet programs start a UTF-8 CSV with a byte order mark.
void drop_byte_order_mark(std::vector<CsvRow>& rows) {
  static const std::string kMark = "\xEF\xBB\xBF";
  if (!rows.empty() && !rows[0].fields.empty() && rows[0].fields[0].rfind(kMark, 0) == 0)
    rows[0].fields[0].erase(0, kMark.size());
}

}  // namespace

GenomeMatrix read_genome_file(const std::string& path, std::size_t genome_size) {
  std::vector<CsvRow> rows = read_csv(path);
  drop_byte_order_mark(rows);
  GenomeMatrix genomes(0, genome_size);
  std::vector<double> genes(genome_size);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const CsvRow& row = rows[r];
    const std::string where = path + ":" + std::to_string(row.line) + ": ";
    if (r == 0 && is_header(row)) continue;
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
