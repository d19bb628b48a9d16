#pragma once
// Seeded mutations of a valid input file, for the fuzz tests of the input
// readers: the kinds of damage a file meets in practice (cut short, a byte
// changed, a number typed huge or pasted as NaN, saved with other line
// endings). The same seed gives the same mutations on every machine: the
// generator's raw output is used, never a library distribution.
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace serene::testing {

class InputMutator {
 public:
  explicit InputMutator(std::uint64_t seed) : random_(seed) {}

  // A number in [0, n), n >= 1.
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(random_() % n); }

  // The text cut at a random byte (possibly to nothing).
  std::string truncated(const std::string& text) { return text.substr(0, below(text.size())); }

  // One byte of the text replaced by a random one, or one of its bits flipped.
  std::string byte_flipped(std::string text) {
    if (text.empty()) return text;
    char& byte = text[below(text.size())];
    if (below(2) == 0)
      byte = static_cast<char>(below(256));
    else
      byte = static_cast<char>(byte ^ (1 << below(8)));
    return text;
  }

  // One number of the text (a run of digits, with its sign, point and
  // exponent) replaced by a huge, tiny, non-finite or otherwise odd one. A
  // text without digits comes back unchanged.
  std::string number_replaced(const std::string& text) {
    static const std::vector<std::string> kOdd = {
        "1e308", "-1e308", "1e999", "-1e999", "nan", "NaN", "-nan", "inf", "-inf", "Infinity",
        "1e-320", "-0", "0", "1", "8", "4294967296", "2147483648", "-2147483649", "9223372036854775808",
        "18446744073709551616", "99999999999999999999999", "1048576", "0x10", "1.5", "+3", ""};
    return number_replaced(text, kOdd);
  }
  // The same, with a number from `replacements`.
  std::string number_replaced(const std::string& text, const std::vector<std::string>& replacements) {
    std::vector<std::pair<std::size_t, std::size_t>> numbers;  // [begin, end)
    for (std::size_t at = 0; at < text.size();) {
      if (!is_digit(text[at])) {
        ++at;
        continue;
      }
      std::size_t begin = at;
      if (begin > 0 && (text[begin - 1] == '-' || text[begin - 1] == '.')) --begin;
      while (at < text.size() && (is_digit(text[at]) || text[at] == '.' || text[at] == 'e' || text[at] == 'E' ||
                                  ((text[at] == '-' || text[at] == '+') && (text[at - 1] == 'e' || text[at - 1] == 'E'))))
        ++at;
      numbers.emplace_back(begin, at);
    }
    if (numbers.empty()) return text;
    const auto [begin, end] = numbers[below(numbers.size())];
    return text.substr(0, begin) + replacements[below(replacements.size())] + text.substr(end);
  }

  // The line endings changed: CRLF, CR alone, doubled, or the last one gone.
  std::string line_endings_changed(const std::string& text) {
    std::string changed;
    switch (below(4)) {
      case 0:
        for (char c : text) changed += c == '\n' ? std::string("\r\n") : std::string(1, c);
        return changed;
      case 1:
        for (char c : text) changed += c == '\n' ? '\r' : c;
        return changed;
      case 2:
        for (char c : text) changed += c == '\n' ? std::string("\n\n") : std::string(1, c);
        return changed;
      default:
        changed = text;
        while (!changed.empty() && (changed.back() == '\n' || changed.back() == '\r')) changed.pop_back();
        return changed;
    }
  }

  // One of the four, at random; `kind` names it, for the failure message.
  std::string any(const std::string& text, std::string& kind) {
    switch (below(4)) {
      case 0:
        kind = "truncated";
        return truncated(text);
      case 1:
        kind = "byte flipped";
        return byte_flipped(text);
      case 2:
        kind = "number replaced";
        return number_replaced(text);
      default:
        kind = "line endings changed";
        return line_endings_changed(text);
    }
  }

 private:
  static bool is_digit(char c) { return c >= '0' && c <= '9'; }
  std::mt19937_64 random_;
};

// The text with its bytes other than printable ASCII escaped, shortened to
// `limit` bytes: what a failure message shows of a mutated input.
inline std::string printable(const std::string& text, std::size_t limit = 300) {
  static const char* kHex = "0123456789abcdef";
  std::string shown;
  for (std::size_t i = 0; i < text.size() && i < limit; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      shown += "\\n";
    } else if (c >= 32 && c < 127 && c != '\\') {
      shown += static_cast<char>(c);
    } else {
      shown += "\\x";
      shown += kHex[c >> 4];
      shown += kHex[c & 15];
    }
  }
  return text.size() > limit ? shown + "... (" + std::to_string(text.size()) + " bytes)" : shown;
}

}  // namespace serene::testing
