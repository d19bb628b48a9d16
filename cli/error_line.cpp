#include "cli/error_line.hpp"

#include <vector>

namespace serene {

namespace {

std::string escaped(unsigned char c) {
  switch (c) {
    case '\n': return "\\n";
    case '\r': return "\\r";
    case '\t': return "\\t";
    default: break;
  }
  if (c >= 0x20 && c != 0x7f) return std::string(1, static_cast<char>(c));
  static const char* const kHex = "0123456789abcdef";
  return std::string{'\\', 'x', kHex[c >> 4], kHex[c & 15]};
}

// A byte that continues a UTF-8 character (10xxxxxx).
bool continues_character(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// The text's characters as printed: a control character escaped, a UTF-8
// character whole, so that a cut between two pieces never splits either.
std::vector<std::string> printed_pieces(std::string_view text) {
  std::vector<std::string> pieces;
  for (const char c : text) {
    if (continues_character(c) && !pieces.empty())
      pieces.back() += c;
    else
      pieces.push_back(escaped(static_cast<unsigned char>(c)));
  }
  return pieces;
}

std::size_t printed_size(const std::vector<std::string>& pieces) {
  std::size_t size = 0;
  for (const std::string& piece : pieces) size += piece.size();
  return size;
}

// Long words (paths, mostly) lose their middles, "/tmp/serene_runs...seed_1/config.json",
// first to last, until the pieces fit in `room` or none is left to shorten.
void shorten_long_words(std::vector<std::string>& pieces, std::size_t room) {
  constexpr std::size_t kHead = 16, kTail = 24, kLongWord = kHead + kTail + 8;
  std::size_t size = printed_size(pieces);
  for (std::size_t begin = 0; begin < pieces.size() && size > room;) {
    std::size_t end = begin;
    while (end < pieces.size() && pieces[end] != " ") ++end;
    if (end - begin > kLongWord) {
      const auto first = pieces.begin() + static_cast<long>(begin + kHead);
      const auto last = pieces.begin() + static_cast<long>(end - kTail);
      for (auto piece = first; piece != last; ++piece) size -= piece->size();
      *first = "...";
      size += first->size();
      pieces.erase(first + 1, last);
      end = begin + kHead + 1 + kTail;
    }
    begin = end + 1;
  }
}

}  // namespace

std::string escape_control_characters(std::string_view text) {
  std::string printed;
  for (const std::string& piece : printed_pieces(text)) printed += piece;
  return printed;
}

std::string error_line(const std::string& program, const std::string& message) {
  const std::string prefix = program + ": error: ", elision = " ... ";
  const std::size_t room = kMaxErrorLineChars > prefix.size() + elision.size()
                               ? kMaxErrorLineChars - prefix.size() - elision.size()
                               : 0;
  std::vector<std::string> pieces = printed_pieces(message);
  if (prefix.size() + printed_size(pieces) > kMaxErrorLineChars) shorten_long_words(pieces, room + elision.size());
  std::string line = prefix;
  if (prefix.size() + printed_size(pieces) <= kMaxErrorLineChars) {
    for (const std::string& piece : pieces) line += piece;
    return line;
  }
  // Then the middle goes: a message names what is wrong at its start and
  // often what to do at its end, with the long part (a list) between.
  std::size_t head = 0, head_size = 0;
  while (head < pieces.size() && head_size + pieces[head].size() <= room * 3 / 4) head_size += pieces[head++].size();
  std::size_t tail = pieces.size(), tail_size = 0;
  while (tail > head && head_size + tail_size + pieces[tail - 1].size() <= room) tail_size += pieces[--tail].size();
  for (std::size_t p = 0; p < head; ++p) line += pieces[p];
  line += elision;
  for (std::size_t p = tail; p < pieces.size(); ++p) line += pieces[p];
  return line;
}

}  // namespace serene
