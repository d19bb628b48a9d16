// parse_number reads a genome file's numbers with std::from_chars where it
// can, for speed, and must give exactly what std::strtod gives: the same
// verdict on every string and the same double, bit for bit.
#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "experiment/files/csv.hpp"

namespace serene {
namespace {

// The strtod-only parse that parse_number replaces, as the reference.
bool parse_with_strtod_only(const std::string& field, double& value) {
  if (field.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() && !(errno == ERANGE && std::isinf(value));
}

std::uint64_t bits(double value) {
  std::uint64_t out;
  std::memcpy(&out, &value, sizeof out);
  return out;
}

// Both parses agree on `field`: accepted or not, and to the bit (any NaN
// for a NaN: replay refuses non-finite genes whatever their bits).
void expect_same_as_strtod(const std::string& field) {
  double expected = 0.0, value = 0.0;
  const bool expected_ok = parse_with_strtod_only(field, expected);
  ASSERT_EQ(parse_number(field, value), expected_ok) << "'" << field << "'";
  if (!expected_ok) return;
  if (std::isnan(expected))
    EXPECT_TRUE(std::isnan(value)) << "'" << field << "'";
  else
    EXPECT_EQ(bits(value), bits(expected)) << "'" << field << "' gave " << value << ", strtod " << expected;
}

std::string printed(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

TEST(ParseNumber, AgreesWithStrtodOnEdgeCases) {
  const std::vector<std::string> fields = {
      "0", "-0", "+0", "00", "0.0", "1", "-1", "+1", "+.5", "-.5", ".5", "5.", ".", "+", "-", "", "e5", "1e",
      "1e+", "1e-", "1e5", "1E5", "1e+05", "1e-05", "1.5e3x", "1,5", "1_000", "--1", "+-1", "-+1", "++1",
      " 1", "\v1", "\f1", "\n1", "1 ", "1\v", "0x10", "0x1p3", "-0X1.8P1", "0x", "0x1p", "inf", "-inf", "+inf",
      "INF", "Infinity", "-infinity", "infinit", "nan", "-nan", "NaN", "nan(123)", "nan(", "nanx",
      // Overflow (refused), underflow to a subnormal or to zero (accepted, as strtod gives them).
      "1e309", "-1e400", "1.7976931348623157e308", "1.7976931348623158e308", "1.7976931348623159e308",
      "2.2250738585072014e-308", "2.2250738585072011e-308", "4.9406564584124654e-324", "5e-324", "3e-324",
      "2.4703282292062328e-324", "2.4703282292062327e-324", "1e-400", "-1e-400",
      // Ties and long mantissas: rounding must be exact.
      "9007199254740993", "9007199254740993.0000000000000000000001", "0.1", "0.30000000000000004",
      "1.00000000000000011102230246251565404236316680908203125",
      "1.00000000000000011102230246251565404236316680908203124",
      "1.00000000000000011102230246251565404236316680908203126",
      "123456789012345678901234567890123456789012345678901234567890e-40", std::string(800, '9'),
      "0." + std::string(400, '0') + "1", std::string("1\0" "2", 3), std::string("1\0", 2)};
  for (const std::string& field : fields) expect_same_as_strtod(field);
}

TEST(ParseNumber, AgreesWithStrtodOnRandomDoublesAsWritten) {
  std::mt19937_64 random(20211);
  std::normal_distribution<double> gene(0.0, 1.0);
  std::uniform_int_distribution<int> precision(1, 20);
  for (int i = 0; i < 20000; ++i) {
    // Any bit pattern: subnormals, huge and tiny values, infinities and NaNs.
    std::uint64_t pattern = random();
    double any;
    std::memcpy(&any, &pattern, sizeof any);
    const double normal = gene(random) * std::pow(10.0, static_cast<double>(random() % 9) - 4);
    for (const double value : {any, normal}) {
      expect_same_as_strtod(printed("%.17g", value));
      expect_same_as_strtod(printed("%.16g", value));
      expect_same_as_strtod(printed(("%." + std::to_string(precision(random)) + "e").c_str(), value));
      expect_same_as_strtod(printed("%+.17g", value));
      expect_same_as_strtod(printed("%a", value));
      expect_same_as_strtod(format_exact(value));
    }
  }
}

TEST(ParseNumber, AgreesWithStrtodOnRandomDecimalStrings) {
  std::mt19937_64 random(1074);
  const std::string alphabet = "0123456789";
  for (int i = 0; i < 50000; ++i) {
    std::string field;
    if (random() % 4 == 0) field += random() % 2 ? '-' : '+';
    const int digits = 1 + static_cast<int>(random() % 40);
    const int point = static_cast<int>(random() % (digits + 2)) - 1;  // -1: none
    for (int d = 0; d < digits; ++d) {
      if (d == point) field += '.';
      field += alphabet[random() % 10];
    }
    if (random() % 2) field += (random() % 2 ? "e" : "E") + std::to_string(static_cast<int>(random() % 800) - 400);
    expect_same_as_strtod(field);
  }
}

}  // namespace
}  // namespace serene
