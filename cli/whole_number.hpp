#pragma once
// A flag that takes a whole number in a range. CLI11's own conversion lets a
// number too big for its type saturate and a negative one wrap into an
// unsigned type (and reads "010" as octal); this one refuses what does not
// fit, naming the range, and hands CLI11 the number in plain decimal.
#include <CLI/CLI.hpp>
#include <charconv>
#include <limits>
#include <string>

namespace serene {

template <typename T>
CLI::Validator whole_number_in(T min, T max = std::numeric_limits<T>::max()) {
  const std::string range = std::to_string(min) + ".." + std::to_string(max);
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        T value{};
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (error != std::errc() || stop != end || value < min || value > max)
          return "must be a whole number in " + range + " (got " + text + ")";
        text = std::to_string(value);
        return "";
      },
      "INT in " + range);
}

}  // namespace serene
