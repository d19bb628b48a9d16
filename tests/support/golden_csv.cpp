#include "support/golden_csv.hpp"

#include <sstream>
#include <stdexcept>

#include "experiment/files/csv.hpp"

namespace serene::testing {

std::size_t GoldenTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return c;
  throw std::runtime_error("golden file has no column " + name);
}

double GoldenTable::number(std::size_t row, const std::string& name) const {
  double value = 0.0;
  if (!parse_number(rows.at(row).at(column(name)), value))
    throw std::runtime_error("golden value of " + name + " is not a number");
  return value;
}

const std::string& GoldenTable::text(std::size_t row, const std::string& name) const {
  return rows.at(row).at(column(name));
}

GenomeMatrix GoldenTable::genomes() const {
  // In every golden file the genes g0..g<n-1> are the last columns.
  const std::size_t first = column("g0");
  const std::size_t genes = header.size() - first;
  GenomeMatrix matrix(rows.size(), genes);
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t g = 0; g < genes; ++g)
      if (!parse_number(rows[r].at(first + g), matrix.row(r)[g]))
        throw std::runtime_error("golden gene is not a number");
  return matrix;
}

GoldenTable read_golden(const std::string& file_name) {
  const std::vector<CsvRow> csv = read_csv(std::string(SERENE_TEST_DATA_DIR) + "/" + file_name);
  GoldenTable table;
  table.header = csv.at(0).fields;
  for (std::size_t r = 1; r < csv.size(); ++r) {
    table.rows.push_back(csv[r].fields);
    table.rows.back().resize(table.header.size());  // a trailing empty field
  }
  return table;
}

std::string genome_rows_text(const GenomeMatrix& genomes) {
  std::ostringstream text;
  for (std::size_t r = 0; r < genomes.rows(); ++r)
    for (std::size_t g = 0; g < genomes.genome_size(); ++g)
      text << format_exact(genomes.row(r)[g]) << (g + 1 < genomes.genome_size() ? ',' : '\n');
  return text.str();
}

}  // namespace serene::testing
