#include "experiment/mpi_batches.hpp"

#include <mpi.h>

#include <chrono>
#include <climits>
#include <stdexcept>
#include <vector>

#include "experiment/batch_split.hpp"

namespace serene {

namespace {

enum Command : long long { kStop = 0, kEvaluate = 1 };
constexpr int kFailureTag = 1;

struct BatchHeader {
  long long command = kStop;
  long long rows = 0;
  long long genome_size = 0;
  long long state_columns = 0;
};

void broadcast(BatchHeader& header) { MPI_Bcast(&header, 4, MPI_LONG_LONG, 0, MPI_COMM_WORLD); }

// A slice's outcome on the wire: a status word (0: evaluated), then per row
// bd_x, bd_y, reward, area (exact in a double), and the final state.
std::size_t row_width(std::size_t state_columns) { return 4 + state_columns; }

int mpi_count(std::size_t count) {
  if (count > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error("a batch slice of " + std::to_string(count) + " values is too large for one MPI message");
  return static_cast<int>(count);
}

// Per-rank counts and offsets of `per_row` values for each row of its slice,
// plus `extra` leading values per rank.
struct Layout {
  std::vector<int> counts;
  std::vector<int> offsets;
  std::size_t total = 0;
};

Layout layout(const std::vector<std::size_t>& slices, std::size_t per_row, std::size_t extra) {
  Layout result;
  for (std::size_t rows : slices) {
    result.offsets.push_back(mpi_count(result.total));
    result.counts.push_back(mpi_count(extra + rows * per_row));
    result.total += extra + rows * per_row;
  }
  mpi_count(result.total);
  return result;
}

// Evaluates one slice and packs its outcome; on failure, sets the status word
// and returns the reason in `failure`.
std::vector<double> evaluate_slice(BatchEvaluator* local, const std::string& setup_error, const GenomeMatrix& slice,
                                   std::size_t state_columns, std::string& failure) {
  const std::size_t width = row_width(state_columns);
  std::vector<double> packed(1 + slice.rows() * width, 0.0);
  try {
    if (!local) throw std::runtime_error(setup_error);
    if (local->problem().genome_size != slice.genome_size() || local->final_state_columns().size() != state_columns)
      throw std::runtime_error("this rank runs another task than rank 0 (genome size or final state differs)");
    if (slice.rows() == 0) return packed;
    Evaluations outcomes;
    local->evaluate(slice, outcomes);
    for (std::size_t i = 0; i < slice.rows(); ++i) {
      double* row = packed.data() + 1 + i * width;
      row[0] = outcomes.bd[2 * i];
      row[1] = outcomes.bd[2 * i + 1];
      row[2] = outcomes.reward[i];
      row[3] = outcomes.area[i];
      for (std::size_t c = 0; c < state_columns; ++c) row[4 + c] = outcomes.final_state[i * state_columns + c];
    }
  } catch (const std::exception& error) {
    failure = error.what();
    packed[0] = 1.0;
  }
  return packed;
}

std::string receive_failure(int rank) {
  MPI_Status status;
  MPI_Probe(rank, kFailureTag, MPI_COMM_WORLD, &status);
  int length = 0;
  MPI_Get_count(&status, MPI_CHAR, &length);
  std::string message(static_cast<std::size_t>(length), '\0');
  MPI_Recv(message.data(), length, MPI_CHAR, rank, kFailureTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return message;
}

}  // namespace

SpreadEvaluator::SpreadEvaluator(BatchEvaluator& local, int ranks, SpreadMode mode)
    : local_(local), ranks_(ranks), mode_(mode) {}

bool SpreadEvaluator::worth_spreading(std::size_t rows) const {
  switch (mode_) {
    case SpreadMode::by_time: return rule_.worth_spreading(rows);
    case SpreadMode::always: return rows >= 2;
    case SpreadMode::never: return false;
  }
  return false;
}

void SpreadEvaluator::evaluate(const GenomeMatrix& genomes, Evaluations& out) {
  const bool spreading = worth_spreading(genomes.rows());
  const auto start = std::chrono::steady_clock::now();
  if (spreading)
    spread(genomes, out);
  else
    local_.evaluate(genomes, out);
  rule_.observe(genomes.rows(), spreading ? ranks_ : 1,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

void SpreadEvaluator::spread(const GenomeMatrix& genomes, Evaluations& out) {
  const std::size_t rows = genomes.rows(), genome_size = genomes.genome_size();
  const std::size_t columns = local_.final_state_columns().size(), width = row_width(columns);
  const std::vector<std::size_t> slices = slice_rows(rows, ranks_);
  const Layout genes = layout(slices, genome_size, 0), outcomes = layout(slices, width, 1);

  BatchHeader header{kEvaluate, static_cast<long long>(rows), static_cast<long long>(genome_size),
                     static_cast<long long>(columns)};
  broadcast(header);
  GenomeMatrix own(slices[0], genome_size);
  MPI_Scatterv(genomes.data(), genes.counts.data(), genes.offsets.data(), MPI_DOUBLE, own.data(), genes.counts[0],
               MPI_DOUBLE, 0, MPI_COMM_WORLD);
  // Rank 0's own failure waits for the gather: the workers are inside it.
  std::string failure;
  const std::vector<double> own_packed = evaluate_slice(&local_, "", own, columns, failure);
  std::vector<double> packed(outcomes.total);
  MPI_Gatherv(own_packed.data(), outcomes.counts[0], MPI_DOUBLE, packed.data(), outcomes.counts.data(),
              outcomes.offsets.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  for (int r = 1; r < ranks_; ++r)
    if (packed[static_cast<std::size_t>(outcomes.offsets[r])] != 0.0) {
      const std::string message = receive_failure(r);
      if (failure.empty()) failure = "rank " + std::to_string(r) + ": " + message;
    }
  if (!failure.empty()) throw std::runtime_error(failure);

  out.resize(rows, columns);
  std::size_t i = 0;
  for (int r = 0; r < ranks_; ++r) {
    const double* slice = packed.data() + outcomes.offsets[r] + 1;
    for (std::size_t k = 0; k < slices[r]; ++k, ++i) {
      const double* row = slice + k * width;
      out.bd[2 * i] = row[0];
      out.bd[2 * i + 1] = row[1];
      out.reward[i] = row[2];
      out.area[i] = static_cast<int>(row[3]);
      for (std::size_t c = 0; c < columns; ++c) out.final_state[i * columns + c] = row[4 + c];
    }
  }
}

void serve_spread_batches(BatchEvaluator* local, const std::string& setup_error, int rank, int ranks) {
  for (;;) {
    BatchHeader header;
    broadcast(header);
    if (header.command == kStop) return;
    const std::vector<std::size_t> slices = slice_rows(static_cast<std::size_t>(header.rows), ranks);
    const std::size_t columns = static_cast<std::size_t>(header.state_columns);
    GenomeMatrix slice(slices[rank], static_cast<std::size_t>(header.genome_size));
    MPI_Scatterv(nullptr, nullptr, nullptr, MPI_DOUBLE, slice.data(), mpi_count(slice.rows() * slice.genome_size()),
                 MPI_DOUBLE, 0, MPI_COMM_WORLD);
    std::string failure;
    const std::vector<double> packed = evaluate_slice(local, setup_error, slice, columns, failure);
    MPI_Gatherv(packed.data(), mpi_count(packed.size()), MPI_DOUBLE, nullptr, nullptr, nullptr, MPI_DOUBLE, 0,
                MPI_COMM_WORLD);
    if (!failure.empty())
      MPI_Send(failure.data(), mpi_count(failure.size()), MPI_CHAR, 0, kFailureTag, MPI_COMM_WORLD);
  }
}

void stop_spread_workers() {
  BatchHeader header;
  broadcast(header);
}

}  // namespace serene
