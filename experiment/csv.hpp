#pragma once
// Reading the CSV files researchers hand to the binaries (genomes to replay)
// and writing numbers so that they read back exactly.
#include <string>
#include <vector>

namespace serene {

struct CsvRow {
  int line;  // 1-based line number in the file, for error messages
  std::vector<std::string> fields;
};

// Rows of a comma-separated file; blank lines are skipped, fields trimmed.
// Throws std::runtime_error if the file cannot be read.
std::vector<CsvRow> read_csv(const std::string& path);

// Parses a whole field as a double; false if it is not entirely a number.
bool parse_number(const std::string& field, double& value);

// 17 significant digits: reads back as exactly the same double.
std::string format_exact(double value);

}  // namespace serene
