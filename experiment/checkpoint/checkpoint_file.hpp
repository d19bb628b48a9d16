#pragma once
// checkpoint.bin: what a run needs to continue after it was stopped. It holds
// the run's identity (task, algorithm, and its settings: --resume takes them
// back from there) and its evaluation journal. Little-endian binary, doubles bit
// for bit, a checksum at the end:
//
//   magic "SERENECK"              8 bytes
//   format version                u32 (kCheckpointVersion)
//   task, algorithm, settings     strings: u32 length + bytes; settings is
//                                 config.json without "threads", "ranks",
//                                 "version" and "commit" (result_settings),
//                                 as JSON
//   evaluations                   u64
//   simulated seconds             f64 (time spent simulating them)
//   batches                       u64 count, then per batch: u64 size,
//                                 u64 genome hash, size x (bd_dims x
//                                 f64 bd, f64 reward, i32 area)
//   checksum                      u64, Hash64 of every byte before it
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/checkpoint/evaluation_journal.hpp"

namespace serene {

inline constexpr std::uint32_t kCheckpointVersion = 2;  // 1 also held the argv
inline constexpr const char* kCheckpointFileName = "checkpoint.bin";

struct Checkpoint {
  std::string task;
  std::string algorithm;
  std::string settings;  // JSON text
  double simulated_seconds = 0.0;
  EvaluationJournal journal;
};

// A file that is not a readable checkpoint of this format.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string encode_checkpoint(const Checkpoint& checkpoint);
// The file does not record the BD's dimensions: the task gives them
// (TaskBinding::bd_dims). Throws CheckpointError: bad magic, other format
// version, truncated, or corrupt.
Checkpoint decode_checkpoint(const std::string& bytes, std::size_t bd_dims);

// Atomically (temporary file + rename); throws std::runtime_error.
void write_checkpoint(const std::string& path, const Checkpoint& checkpoint);
// Throws CheckpointError naming the path.
Checkpoint read_checkpoint(const std::string& path, std::size_t bd_dims);

}  // namespace serene
