#include "experiment/mpi/mpi_batches.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <stdexcept>
#include <vector>

#include "experiment/mpi/batch_split.hpp"

namespace serene {

namespace {

enum Command : long long { kStop = 0, kEvaluate = 1 };
constexpr int kFailureTag = 1;

struct BatchHeader {
  long long command = kStop;
  long long rows = 0;
  long long genome_size = 0;
  long long state_columns = 0;
  long long bd_dims = 0;
};

void broadcast(BatchHeader& header) { MPI_Bcast(&header, 5, MPI_LONG_LONG, 0, MPI_COMM_WORLD); }

// What a row of a slice's outcome holds.
struct RowShape {
  std::size_t bd_dims;
  std::size_t state_columns;
  // On the wire: the BD, reward, area (exact in a double), then the final state.
  std::size_t width() const { return bd_dims + 2 + state_columns; }
};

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
                                   const RowShape& shape, std::string& failure) {
  const std::size_t width = shape.width(), state_columns = shape.state_columns, dims = shape.bd_dims;
  std::vector<double> packed(1 + slice.rows() * width, 0.0);
  try {
    if (!local) throw std::runtime_error(setup_error);
    if (local->problem().genome_size != slice.genome_size() || local->final_state_columns().size() != state_columns ||
        local->problem().bd_dims() != dims)
      throw std::runtime_error("this rank runs another task than rank 0 (genome size, final state or BD differs)");
    if (slice.rows() == 0) return packed;
    Evaluations outcomes;
    local->evaluate(slice, outcomes);
    for (std::size_t i = 0; i < slice.rows(); ++i) {
      double* row = packed.data() + 1 + i * width;
      std::copy_n(outcomes.bd_of(i), dims, row);
      row[dims] = outcomes.reward[i];
      row[dims + 1] = outcomes.area[i];
      std::copy_n(outcomes.final_state.data() + i * state_columns, state_columns, row + dims + 2);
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
  const RowShape shape{local_.problem().bd_dims(), local_.final_state_columns().size()};
  const std::size_t columns = shape.state_columns, dims = shape.bd_dims, width = shape.width();
  const std::vector<std::size_t> slices = slice_rows(rows, ranks_);
  const Layout genes = layout(slices, genome_size, 0), outcomes = layout(slices, width, 1);

  BatchHeader header{kEvaluate, static_cast<long long>(rows), static_cast<long long>(genome_size),
                     static_cast<long long>(columns), static_cast<long long>(dims)};
  broadcast(header);
  GenomeMatrix own(slices[0], genome_size);
  MPI_Scatterv(genomes.data(), genes.counts.data(), genes.offsets.data(), MPI_DOUBLE, own.data(), genes.counts[0],
               MPI_DOUBLE, 0, MPI_COMM_WORLD);
  // Rank 0's own failure waits for the gather: the workers are inside it.
  std::string failure;
  const std::vector<double> own_packed = evaluate_slice(&local_, "", own, shape, failure);
  std::vector<double> packed(outcomes.total);
  MPI_Gatherv(own_packed.data(), outcomes.counts[0], MPI_DOUBLE, packed.data(), outcomes.counts.data(),
              outcomes.offsets.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  for (int r = 1; r < ranks_; ++r)
    if (packed[static_cast<std::size_t>(outcomes.offsets[r])] != 0.0) {
      const std::string message = receive_failure(r);
      if (failure.empty()) failure = "rank " + std::to_string(r) + ": " + message;
    }
  if (!failure.empty()) throw std::runtime_error(failure);

  out.bd_dims = dims;
  out.resize(rows, columns);
  std::size_t i = 0;
  for (int r = 0; r < ranks_; ++r) {
    const double* slice = packed.data() + outcomes.offsets[r] + 1;
    for (std::size_t k = 0; k < slices[r]; ++k, ++i) {
      const double* row = slice + k * width;
      std::copy_n(row, dims, out.bd_of(i));
      out.reward[i] = row[dims];
      out.area[i] = static_cast<int>(row[dims + 1]);
      std::copy_n(row + dims + 2, columns, out.final_state.data() + i * columns);
    }
  }
}

void serve_spread_batches(BatchEvaluator* local, const std::string& setup_error, int rank, int ranks) {
  for (;;) {
    BatchHeader header;
    broadcast(header);
    if (header.command == kStop) return;
    const std::vector<std::size_t> slices = slice_rows(static_cast<std::size_t>(header.rows), ranks);
    const RowShape shape{static_cast<std::size_t>(header.bd_dims), static_cast<std::size_t>(header.state_columns)};
    GenomeMatrix slice(slices[rank], static_cast<std::size_t>(header.genome_size));
    MPI_Scatterv(nullptr, nullptr, nullptr, MPI_DOUBLE, slice.data(), mpi_count(slice.rows() * slice.genome_size()),
                 MPI_DOUBLE, 0, MPI_COMM_WORLD);
    std::string failure;
    const std::vector<double> packed = evaluate_slice(local, setup_error, slice, shape, failure);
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
