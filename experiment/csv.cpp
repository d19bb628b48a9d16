#include "experiment/csv.hpp"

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

// std::strtod's answer, which parse_number must give: a NUL-terminated copy.
bool parse_with_strtod(std::string_view field, double& value) {
  const std::string text(field);
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  // Underflow to a tiny value is fine; overflow to infinity is not a number we accept.
  return end == text.c_str() + text.size() && !(errno == ERANGE && std::isinf(value));
}

}  // namespace

CsvReader::CsvReader(const std::string& path) : path_(path), in_(path) {
  if (!in_) throw BadInputFile("cannot read " + path + ": " + std::strerror(errno));
}

bool CsvReader::next(int& line_number, std::vector<std::string_view>& fields) {
  while (std::getline(in_, line_)) {
    ++line_number_;
    if (trim(line_).empty()) continue;
    fields.clear();
    const std::string_view line(line_);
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
  if (in_.bad()) throw BadInputFile("cannot read " + path_);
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
  return !field.empty() && parse_with_strtod(field, value);
}

std::string format_exact(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}  // namespace serene
