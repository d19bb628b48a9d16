#pragma once
// How a batch is shared out over the ranks of a run: whether it is worth
// sending at all (SpreadRule), and which consecutive rows each rank
// evaluates (slice_rows: a rank's slice, which its threads split again into
// tiles, engine/parallel.hpp). The outcomes do not depend on either: every
// genome is evaluated alone, so only the speed does.
#include <cstddef>
#include <vector>

namespace serene {

// A batch is spread when rank 0 alone would take at least this long. The
// time, not the number of genomes, decides: a spread costs up to about a
// millisecond of messages and waiting on a loaded machine, while a genome
// costs 0.1 ms (arm) to 1.5 s (ant). bench/README.md, "MPI: batch latency of the spread", has the
// figures this is chosen from.
constexpr double kMinSpreadSeconds = 0.010;

// Learns the time one genome takes on one rank from the batches it is told
// about, and spreads a batch when its estimated time alone reaches
// kMinSpreadSeconds. Until it has seen a batch, it spreads.
class SpreadRule {
 public:
  bool worth_spreading(std::size_t rows) const;
  // A batch of `rows` took `seconds` over `ranks` ranks (1: rank 0 alone).
  void observe(std::size_t rows, int ranks, double seconds);

 private:
  double seconds_per_genome_ = -1.0;  // negative: nothing seen yet
};

// Which batches a run spreads: by SpreadRule, or (for measurements) every
// batch of at least 2 rows, or none.
enum class SpreadMode { by_time, always, never };

// Row counts per rank for `rows` rows over `ranks` ranks: as equal as
// possible, the first ranks taking one more when it does not divide. Rank 0
// keeps the first slice. Every rank computes the same split from the batch
// size alone, so only the genomes travel.
std::vector<std::size_t> slice_rows(std::size_t rows, int ranks);

}  // namespace serene
