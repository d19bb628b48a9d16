#include "experiment/files/content_hash.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "experiment/files/hash64.hpp"

namespace serene {

std::string content_hash(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream bytes;
  if (file) bytes << file.rdbuf();  // an empty file inserts nothing: not an error
  if (!file || file.bad()) throw std::runtime_error("cannot read " + path + " to hash it");
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash_bytes(bytes.str())));
  return text;
}

}  // namespace serene
