#include "experiment/files/genome_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cli/error_line.hpp"

namespace serene {

namespace {

// A gene is a number: %.17g takes 24 characters, spreadsheets fewer. The
// bound keeps a row's memory that of its genes, whatever the file holds.
constexpr std::size_t kMaxGeneChars = 128;

// A header names columns: no cell of it is a number (g0,g1,... or any other
// names), too large for a double or not. A row with a number in it is a
// genome, typos and all.
bool is_header(const std::vector<std::string_view>& fields) {
  double value = 0.0;
  return std::none_of(fields.begin(), fields.end(),
                      [&](std::string_view cell) { return parse_number(cell, value) || overflows_double(cell); });
}

// Spreadsheet programs start a UTF-8 CSV with a byte order mark.
void drop_byte_order_mark(std::vector<std::string_view>& fields) {
  constexpr std::string_view kMark = "\xEF\xBB\xBF";
  if (!fields.empty() && fields[0].substr(0, kMark.size()) == kMark) fields[0].remove_prefix(kMark.size());
}

}  // namespace

GenomeFileReader::GenomeFileReader(const std::string& path, std::size_t genome_size)
    : path_(path), genome_size_(genome_size), csv_(path, genome_size * (kMaxGeneChars + 1)) {}

bool GenomeFileReader::read_block(std::size_t max_rows, GenomeMatrix& block) {
  block.resize(0, genome_size_);  // keeps its capacity: a block's memory is reused
  std::size_t rows = 0;
  int line = 0;
  while (rows < max_rows && csv_.next(line, fields_)) {
    const bool first_row = first_row_;
    first_row_ = false;
    if (first_row) {
      drop_byte_order_mark(fields_);
      if (is_header(fields_)) continue;
    }
    const auto bad_row = [&](const std::string& what) {
      return BadInputFile(path_ + ":" + std::to_string(line) + ": " + what);
    };
    if (fields_.size() != genome_size_)
      throw bad_row("expected " + std::to_string(genome_size_) + " genes, found " + std::to_string(fields_.size()));
    block.resize(rows + 1, genome_size_);
    double* genes = block.row(rows);
    for (std::size_t g = 0; g < genome_size_; ++g) {
      const std::string_view cell = fields_[g];
      const auto bad_gene = [&](const std::string& what) {
        return bad_row("gene " + std::to_string(g) + " " + what);
      };
      if (cell.size() > kMaxGeneChars)
        throw bad_gene("is longer than " + std::to_string(kMaxGeneChars) + " characters");
      if (!parse_number(cell, genes[g]))
        throw bad_gene((overflows_double(cell) ? "is out of a double's range: '" : "is not a number: '") +
                       escape_control_characters(cell) + "'");
      if (!std::isfinite(genes[g])) throw bad_gene("is not finite: '" + escape_control_characters(cell) + "'");
    }
    ++rows;
  }
  genomes_ += rows;
  if (genomes_ == 0) throw BadInputFile(path_ + ": no genomes");
  return rows > 0;
}

GenomeMatrix read_genome_file(const std::string& path, std::size_t genome_size) {
  GenomeFileReader reader(path, genome_size);
  GenomeMatrix genomes;
  reader.read_block(std::numeric_limits<std::size_t>::max(), genomes);
  return genomes;
}

}  // namespace serene
