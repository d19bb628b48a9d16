#include "experiment/files/csv.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace serene {

namespace {

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

enum class StrtodReading { number, overflow, not_a_number };

// std::strtod's answer, which parse_number must give: a NUL-terminated copy.
// Underflow to a tiny value is a number; overflow to infinity is told apart.
StrtodReading read_with_strtod(std::string_view field, double& value) {
  const std::string text(field);
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return StrtodReading::not_a_number;
  return errno == ERANGE && std::isinf(value) ? StrtodReading::overflow : StrtodReading::number;
}

}  // namespace

CsvReader::CsvReader(const std::string& path, std::size_t max_line_chars)
    : path_(path), in_(path), line_(max_line_chars + 1, '\0') {
  if (!in_) throw BadInputFile("cannot read " + path + ": " + std::strerror(errno));
}

bool CsvReader::read_line(std::string_view& line) {
  in_.getline(line_.data(), static_cast<std::streamsize>(line_.size()));
  const auto read = static_cast<std::size_t>(in_.gcount());
  if (in_.bad()) throw BadInputFile("cannot read " + path_);
  if (in_.eof()) {  // a last line without its line end, or nothing left
    if (read == 0) return false;
    line = std::string_view(line_.data(), read);
  } else if (in_.fail()) {  // the buffer filled before a line end
    throw BadInputFile(path_ + ":" + std::to_string(line_number_ + 1) + ": the line is longer than " +
                       std::to_string(line_.size() - 1) + " characters");
  } else {
    line = std::string_view(line_.data(), read - 1);  // getline counted the line end too
  }
  ++line_number_;
  return true;
}

bool CsvReader::next(int& line_number, std::vector<std::string_view>& fields) {
  std::string_view line;
  while (read_line(line)) {
    if (trim(line).empty()) continue;
    fields.clear();
    // n commas make n + 1 fields, a trailing comma an empty last one.
    for (std::size_t begin = 0;;) {
      const std::size_t comma = line.find(',', begin);
      fields.push_back(trim(line.substr(begin, comma == std::string_view::npos ? comma : comma - begin)));
      if (comma == std::string_view::npos) break;
      begin = comma + 1;
    }
    line_number = line_number_;
    return true;
  }
  return false;
}

std::vector<CsvRow> read_csv(const std::string& path) {
  CsvReader reader(path);
  std::vector<CsvRow> rows;
  int line = 0;
  std::vector<std::string_view> fields;
  while (reader.next(line, fields)) rows.push_back({line, std::vector<std::string>(fields.begin(), fields.end())});
  return rows;
}

bool parse_number(std::string_view field, double& value) {
  // std::from_chars rounds as exactly as strtod and is several times faster,
  // but reads a subset of strtod's syntax (no leading '+', whitespace or hex)
  // and reports underflow as an error: whatever it does not take whole,
  // strtod decides.
  const char* end = field.data() + field.size();
  const auto [stop, error] = std::from_chars(field.data(), end, value);
  if (error == std::errc() && stop == end) return true;
  return read_with_strtod(field, value) == StrtodReading::number;
}

bool overflows_double(std::string_view field) {
  double value = 0.0;
  return read_with_strtod(field, value) == StrtodReading::overflow;
}

std::string format_exact(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}  // namespace serene
