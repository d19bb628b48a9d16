#pragma once
// Reading the CSV files researchers hand to the binaries (genomes to replay)
// and writing numbers so that they read back exactly.
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace serene {

// A CSV file that cannot be read, or that holds a bad row: bad input.
struct BadInputFile : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CsvRow {
  int line;  // 1-based line number in the file, for error messages
  std::vector<std::string> fields;
};

// A comma-separated file, one row at a time: blank lines are skipped and
// fields trimmed of spaces, tabs and carriage returns. The fields view the
// reader's line buffer, valid until the next call.
class CsvReader {
 public:
  // Throws BadInputFile if the file cannot be opened. Lines are at most
  // `max_line_chars` long: the reader holds no more than that, whatever the
  // file (a line of millions of commas, /dev/zero).
  explicit CsvReader(const std::string& path, std::size_t max_line_chars = 1 << 20);
  // The next non-blank row; false at the end. Throws BadInputFile on a read
  // error or a line longer than the bound ("FILE:LINE: the line is longer than N characters").
  bool next(int& line_number, std::vector<std::string_view>& fields);

 private:
  // The next line into line_ (without its line end); false at the end.
  bool read_line(std::string_view& line);

  std::string path_;
  std::ifstream in_;
  std::string line_;  // max_line_chars + 1 bytes: getline's room for a line and its NUL
  int line_number_ = 0;
};

// Every row of a comma-separated file, as CsvReader reads them.
std::vector<CsvRow> read_csv(const std::string& path);

// Parses a whole field as a double, exactly as std::strtod does (C locale);
// false if it is not entirely a number or overflows to infinity.
bool parse_number(std::string_view field, double& value);
// Whether the field is entirely a number too large for a double (1e400),
// which parse_number refuses: a number all the same, not a column name.
bool overflows_double(std::string_view field);

// 17 significant digits: reads back as exactly the same double.
std::string format_exact(double value);

}  // namespace serene
