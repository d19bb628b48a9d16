// RankWorld in a build without MPI: always this process alone.
#include "experiment/mpi/rank_world.hpp"

#include "engine/parallel.hpp"

namespace serene {

RankWorld::RankWorld(int&, char**&) {}
RankWorld::~RankWorld() = default;

int RankWorld::threads_per_rank() const { return available_cores(); }

std::unique_ptr<BatchEvaluator> RankWorld::spread(BatchEvaluator&, SpreadMode) const { return nullptr; }

// Alone, this process is rank 0: there are no workers to serve or stop.
void RankWorld::serve(BatchEvaluator*, const std::string&) const {}
void RankWorld::stop_workers() const {}
void RankWorld::error_line_printed() const {}

std::string RankWorld::broadcast_from_root(const std::string& text) const { return text; }
std::vector<std::string> RankWorld::gather_at_root(const std::string& text) const { return {text}; }

}  // namespace serene
