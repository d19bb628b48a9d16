#pragma once
// The memory of the machine a process runs on, so that settings whose data
// could never fit are refused by name before any of it is allocated (and
// touched: an allocation that fails late has cost gigabytes and seconds).

#include <string>

namespace serene {

// In bytes (the kernel's count of physical pages); 0 if it cannot tell.
double physical_memory_bytes();

// Throws std::invalid_argument "<what> need <bytes> of memory, more than this
// machine's <memory>" when `bytes` exceed the machine's memory.
void require_physical_memory(double bytes, const std::string& what);

}  // namespace serene
