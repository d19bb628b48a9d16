#pragma once
// The one line a binary prints for an error (docs/cli.md, "Errors"):
// "<program>: error: <message>". A message quotes what the user gave (paths,
// CSV cells, checkpoint fields), so its control characters are escaped, lest
// a newline split the line or a NUL cut it, and the line is cut to
// kMaxErrorLineChars, lest a crafted input flood the terminal.
#include <cstddef>
#include <string>
#include <string_view>

namespace serene {

inline constexpr std::size_t kMaxErrorLineChars = 240;

// The line without its newline: at most kMaxErrorLineChars bytes, printable
// but for the bytes of UTF-8 characters, which pass (never cut in two).
// Control characters become \n, \r, \t or \xHH. A longer line first loses
// the middles of its long words (paths: "/tmp/serene_runs...seed_1/config.json"),
// then, if need be, the middle of its message, marked " ... ".
std::string error_line(const std::string& program, const std::string& message);

// `text` with its control characters escaped as error_line() does: for a
// file's bytes quoted in an exception's message, whose what() a NUL would end.
std::string escape_control_characters(std::string_view text);

}  // namespace serene
