#include "experiment/atomic_file.hpp"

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
  const std::string temporary = path + kTemporaryMark + std::to_string(getpid());
  // Whatever holds the temporary's name (a FIFO would block the open, a link
  // would redirect the write) goes first; the file is then created afresh.
  std::remove(temporary.c_str());
  const int descriptor = open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  std::FILE* file = descriptor < 0 ? nullptr : fdopen(descriptor, "wb");
  if (!file) {
    const int open_errno = errno;
    if (descriptor >= 0) close(descriptor);
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(open_errno));
  }
  const bool written = std::fwrite(content.data(), 1, content.size(), file) == content.size();
  const bool flushed = std::fflush(file) == 0 && fsync(fileno(file)) == 0;
  const int saved_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !flushed || !closed) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(saved_errno));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int rename_errno = errno;
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(rename_errno));
  }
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
