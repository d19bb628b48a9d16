// RankWorld in a build with MPI.
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/parallel.hpp"
#include "experiment/mpi/mpi_batches.hpp"
#include "experiment/mpi/rank_world.hpp"

namespace serene {

namespace {

// Only a process started by a launcher joins a world: a plain run of the
// binary stays exactly as without MPI (no MPI_Init, no runtime).
bool started_by_mpi_launcher() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(variable)) return true;
  return false;
}

// When a rank dies, the launcher kills the others with SIGTERM: rank 0 says
// why in its one error line before it goes, unless it has said its line
// already. Every file it wrote is whole (written atomically), so the run
// folder stays valid.
std::string launcher_stop_line;
volatile std::sig_atomic_t error_line_said = 0;

extern "C" void explain_launcher_stop(int signal_number) {
  if (!error_line_said) {
    const ssize_t ignored = write(STDERR_FILENO, launcher_stop_line.data(), launcher_stop_line.size());
    (void)ignored;
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

RankWorld::RankWorld(int& argc, char**& argv) {
  if (!started_by_mpi_launcher()) return;
  int provided = 0;
  // OpenMP threads evaluate, only the main thread talks.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  joined_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &ranks_on_node_);
  MPI_Comm_free(&node);
  if (is_root() && size_ > 1) {
    const std::string path = argc > 0 ? argv[0] : "serene";
    launcher_stop_line = path.substr(path.find_last_of('/') + 1) +
                         ": error: stopped by the MPI launcher, most likely because another rank died or its node "
                         "could not be reached; the files already written in --out stay valid\n";
    std::signal(SIGTERM, explain_launcher_stop);
  }
}

RankWorld::~RankWorld() {
  if (joined_) MPI_Finalize();
}

int RankWorld::threads_per_rank() const {
  // A launcher that binds a rank to some cores narrows available_cores().
  const long node_cores = sysconf(_SC_NPROCESSORS_ONLN);
  const int shared = static_cast<int>(std::max(1L, node_cores / ranks_on_node_));
  return std::max(1, std::min(available_cores(), shared));
}

std::unique_ptr<BatchEvaluator> RankWorld::spread(BatchEvaluator& local, SpreadMode mode) const {
  if (size_ == 1) return nullptr;
  return std::make_unique<SpreadEvaluator>(local, size_, mode);
}

void RankWorld::serve(BatchEvaluator* local, const std::string& setup_error) const {
  serve_spread_batches(local, setup_error, rank_, size_);
}

void RankWorld::stop_workers() const {
  if (size_ > 1) stop_spread_workers();
}

void RankWorld::error_line_printed() const { error_line_said = 1; }

// Campaign texts are a few hundred bytes (a grid, a tally): far below int's range.
std::string RankWorld::broadcast_from_root(const std::string& text) const {
  if (size_ == 1) return text;
  int length = static_cast<int>(text.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string shared = is_root() ? text : std::string(static_cast<std::size_t>(length), '\0');
  MPI_Bcast(shared.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
  return shared;
}

std::vector<std::string> RankWorld::gather_at_root(const std::string& text) const {
  if (size_ == 1) return {text};
  int length = static_cast<int>(text.size());
  std::vector<int> lengths(is_root() ? size_ : 0), offsets(is_root() ? size_ : 0);
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  int total = 0;
  for (std::size_t r = 0; r < lengths.size(); ++r) {
    offsets[r] = total;
    total += lengths[r];
  }
  std::string all(static_cast<std::size_t>(total), '\0');
  MPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> texts;
  for (std::size_t r = 0; r < lengths.size(); ++r) texts.push_back(all.substr(offsets[r], lengths[r]));
  return texts;
}

}  // namespace serene
