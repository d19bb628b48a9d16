#include "experiment/files/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace serene {

namespace {
constexpr const char* kTemporaryMark = ".tmp-";  // followed by the writer's pid
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFileWriter file(path);
  file.write(content);
  file.commit();
}

AtomicFileWriter::AtomicFileWriter(std::string path)
    : path_(std::move(path)), temporary_(path_ + kTemporaryMark + std::to_string(getpid())) {
  // Whatever holds the temporary's name (a FIFO would block the open, a link
  // would redirect the write) goes first; the file is then created afresh.
  std::remove(temporary_.c_str());
  const int descriptor = open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  file_ = descriptor < 0 ? nullptr : fdopen(descriptor, "wb");
  if (!file_) {
    const int open_errno = errno;
    if (descriptor >= 0) close(descriptor);
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(open_errno));
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!file_) return;  // committed, or already cleaned up by fail()
  std::fclose(file_);
  std::remove(temporary_.c_str());
}

void AtomicFileWriter::write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail(errno);
}

void AtomicFileWriter::commit() {
  if (std::fflush(file_) != 0 || fsync(fileno(file_)) != 0) fail(errno);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed || std::rename(temporary_.c_str(), path_.c_str()) != 0) fail(errno);
}

// Gives up: the temporary goes, `path` stays as it was.
void AtomicFileWriter::fail(int error) {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::remove(temporary_.c_str());
  throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(error));
}

std::string temporary_target(const std::string& name) {
  const std::size_t mark = name.rfind(kTemporaryMark);
  if (mark == std::string::npos) return "";
  const std::size_t pid = mark + std::strlen(kTemporaryMark);
  if (pid == name.size() || name.find_first_not_of("0123456789", pid) != std::string::npos) return "";
  return name.substr(0, mark);
}

void remove_abandoned_temporaries(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code error;
  std::vector<fs::path> abandoned;
  for (const auto& entry : fs::directory_iterator(dir, error))
    if (!temporary_target(entry.path().filename().string()).empty()) abandoned.push_back(entry.path());
  for (const fs::path& path : abandoned) fs::remove(path, error);
}

}  // namespace serene
