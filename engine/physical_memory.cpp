#include "engine/physical_memory.hpp"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace serene {

namespace {

std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
  return text;
}

}  // namespace

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page_size = sysconf(_SC_PAGESIZE);
  return pages > 0 && page_size > 0 ? static_cast<double>(pages) * static_cast<double>(page_size) : 0.0;
}

void require_physical_memory(double bytes, const std::string& what) {
  const double machine = physical_memory_bytes();
  if (machine > 0 && bytes > machine)
    throw std::invalid_argument(what + " need " + gigabytes(bytes) + " of memory, more than this machine's " +
                                gigabytes(machine));
}

}  // namespace serene
