#include "experiment/checkpoint/checkpoint_file.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiment/files/atomic_file.hpp"
#include "experiment/files/hash64.hpp"

namespace serene {

namespace {

constexpr char kMagic[8] = {'S', 'E', 'R', 'E', 'N', 'E', 'C', 'K'};

// Little-endian writer into a byte string.
class Encoder {
 public:
  void u32(std::uint32_t value) { unsigned_bytes(value, 4); }
  void u64(std::uint64_t value) { unsigned_bytes(value, 8); }
  void i32(std::int32_t value) { u32(static_cast<std::uint32_t>(value)); }
  void f64(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    u64(bits);
  }
  void text(const std::string& value) {
    u32(static_cast<std::uint32_t>(value.size()));
    bytes_ += value;
  }
  void raw(const char* data, std::size_t size) { bytes_.append(data, size); }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
  void unsigned_bytes(std::uint64_t value, int count) {
    for (int b = 0; b < count; ++b) bytes_.push_back(static_cast<char>((value >> (8 * b)) & 0xFF));
  }
};

// Little-endian reader that refuses to run past the end.
class Decoder {
 public:
  explicit Decoder(const std::string& bytes) : bytes_(bytes) {}
  std::uint32_t u32() { return static_cast<std::uint32_t>(unsigned_bytes(4)); }
  std::uint64_t u64() { return unsigned_bytes(8); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f64() {
    const std::uint64_t bits = u64();
    double value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
  std::string text() {
    const std::size_t size = u32();
    need(size);
    std::string value = bytes_.substr(at_, size);
    at_ += size;
    return value;
  }
  std::string raw(std::size_t size) {
    need(size);
    std::string value = bytes_.substr(at_, size);
    at_ += size;
    return value;
  }
  // Refuses a count whose records could not fit in the bytes left, before
  // anything is allocated for them.
  std::uint64_t count(std::size_t bytes_per_item) {
    const std::uint64_t value = u64();
    if (value > (bytes_.size() - at_) / bytes_per_item) throw CheckpointError("is truncated");
    return value;
  }
  std::size_t position() const { return at_; }

 private:
  const std::string& bytes_;
  std::size_t at_ = 0;
  void need(std::size_t size) const {
    if (size > bytes_.size() - at_) throw CheckpointError("is truncated");
  }
  std::uint64_t unsigned_bytes(int count) {
    need(count);
    std::uint64_t value = 0;
    for (int b = 0; b < count; ++b) value |= std::uint64_t(static_cast<unsigned char>(bytes_[at_ + b])) << (8 * b);
    at_ += count;
    return value;
  }
};

std::uint64_t checksum(const std::string& bytes, std::size_t size) {
  return hash_bytes(std::string_view(bytes).substr(0, size));
}

// bd_dims doubles, the reward, the area.
std::size_t bytes_per_evaluation(std::size_t bd_dims) { return (bd_dims + 1) * 8 + 4; }
constexpr std::size_t kBytesPerBatchHeader = 2 * 8;

}  // namespace

std::string encode_checkpoint(const Checkpoint& checkpoint) {
  const EvaluationJournal& journal = checkpoint.journal;
  Encoder out;
  out.bytes().reserve(256 + journal.batches() * kBytesPerBatchHeader + journal.evaluations() * bytes_per_evaluation(journal.bd_dims()));
  out.raw(kMagic, sizeof kMagic);
  out.u32(kCheckpointVersion);
  out.text(checkpoint.task);
  out.text(checkpoint.algorithm);
  out.text(checkpoint.settings);
  out.u64(static_cast<std::uint64_t>(journal.evaluations()));
  out.f64(checkpoint.simulated_seconds);
  out.u64(journal.batches());
  std::size_t evaluation = 0;
  for (std::size_t b = 0; b < journal.batches(); ++b) {
    out.u64(journal.batch(b).size);
    out.u64(journal.batch(b).genome_hash);
    for (std::size_t i = 0; i < journal.batch(b).size; ++i, ++evaluation) {
      for (std::size_t d = 0; d < journal.bd_dims(); ++d) out.f64(journal.bd()[journal.bd_dims() * evaluation + d]);
      out.f64(journal.reward()[evaluation]);
      out.i32(journal.area()[evaluation]);
    }
  }
  out.u64(checksum(out.bytes(), out.bytes().size()));
  return std::move(out.bytes());
}

Checkpoint decode_checkpoint(const std::string& bytes, std::size_t bd_dims) {
  Decoder in(bytes);
  if (bytes.size() < sizeof kMagic || bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw CheckpointError("is not a SERENE checkpoint (bad magic)");
  in.raw(sizeof kMagic);
  const std::uint32_t version = in.u32();
  if (version != kCheckpointVersion)
    throw CheckpointError("has format version " + std::to_string(version) + "; this build reads version " +
                          std::to_string(kCheckpointVersion));
  Checkpoint checkpoint;
  checkpoint.task = in.text();
  checkpoint.algorithm = in.text();
  checkpoint.settings = in.text();
  const std::uint64_t evaluations = in.u64();
  checkpoint.simulated_seconds = in.f64();
  const std::uint64_t batches = in.count(kBytesPerBatchHeader);
  Evaluations outcomes;
  outcomes.bd_dims = bd_dims;
  for (std::uint64_t b = 0; b < batches; ++b) {
    const std::uint64_t size = in.count(bytes_per_evaluation(bd_dims));
    const std::uint64_t genome_hash = in.u64();
    outcomes.resize(size, 0);
    for (std::size_t i = 0; i < size; ++i) {
      for (std::size_t d = 0; d < bd_dims; ++d) outcomes.bd_of(i)[d] = in.f64();
      outcomes.reward[i] = in.f64();
      outcomes.area[i] = in.i32();
    }
    checkpoint.journal.append(genome_hash, outcomes);
  }
  const std::size_t payload = in.position();
  if (in.u64() != checksum(bytes, payload)) throw CheckpointError("is corrupt (checksum mismatch)");
  if (in.position() != bytes.size()) throw CheckpointError("is corrupt (bytes after the checksum)");
  if (static_cast<std::uint64_t>(checkpoint.journal.evaluations()) != evaluations)
    throw CheckpointError("is corrupt (its evaluation count disagrees with its journal)");
  if (!(checkpoint.simulated_seconds >= 0) || !std::isfinite(checkpoint.simulated_seconds))
    throw CheckpointError("is corrupt (its simulated seconds are not a finite time)");
  return checkpoint;
}

void write_checkpoint(const std::string& path, const Checkpoint& checkpoint) {
  write_file_atomically(path, encode_checkpoint(checkpoint));
}

Checkpoint read_checkpoint(const std::string& path, std::size_t bd_dims) {
  // A FIFO or a device there would block the read or never end it.
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw CheckpointError(path + " is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("cannot read " + path);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  try {
    return decode_checkpoint(bytes.str(), bd_dims);
  } catch (const CheckpointError& error) {
    throw CheckpointError(path + " " + error.what());
  }
}

}  // namespace serene
