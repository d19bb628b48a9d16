#pragma once
// Genomes to replay: one per row, genes only, an optional header row.
#include <string>
#include <string_view>
#include <vector>

#include "engine/genome_matrix.hpp"
#include "experiment/files/csv.hpp"

namespace serene {

// Reads a genome file a block of rows at a time, so that a file of any size
// needs the memory of one block. Every error is a BadInputFile naming the
// file and line of the first bad row: wrong number of genes, a non-numeric or
// non-finite gene, or no genomes at all.
class GenomeFileReader {
 public:
  GenomeFileReader(const std::string& path, std::size_t genome_size);
  // Replaces `block` by the next genomes of the file, at most `max_rows`;
  // false, with `block` empty, once every genome has been read.
  bool read_block(std::size_t max_rows, GenomeMatrix& block);

 private:
  std::string path_;
  std::size_t genome_size_;
  CsvReader csv_;
  std::vector<std::string_view> fields_;
  bool first_row_ = true;
  std::size_t genomes_ = 0;
};

// Every genome of the file at once.
GenomeMatrix read_genome_file(const std::string& path, std::size_t genome_size);

}  // namespace serene
