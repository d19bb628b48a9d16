#pragma once
// Output files are written to a temporary name in the same folder and then
// renamed over the target, so a killed run never leaves a half-written file
// where a good one was.
#include <cstdio>
#include <string>
#include <string_view>

namespace serene {

// Throws std::runtime_error naming the path if it cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

// The name whose temporary `name` is ("metrics.csv" for "metrics.csv.tmp-42"),
// or "" if `name` is not a temporary of write_file_atomically.
std::string temporary_target(const std::string& name);

// The same for a file written piece by piece: the pieces go to the
// temporary, and commit() renames it over `path`. Destroyed before commit()
// (an error on the way), it removes the temporary: `path` stays as it was.
// Each call throws std::runtime_error naming the path if it cannot write.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter();

  void write(std::string_view text);
  // Flushes to disk (fsync) and renames.
  void commit();

 private:
  [[noreturn]] void fail(int error);

  std::string path_;
  std::string temporary_;
  std::FILE* file_ = nullptr;
};

// Removes the temporaries ("<name>.tmp-<pid>") that writers killed before
// their rename left in `dir`.
void remove_abandoned_temporaries(const std::string& dir);

}  // namespace serene
