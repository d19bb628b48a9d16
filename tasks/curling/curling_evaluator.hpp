#pragma once
// Batch evaluation of Curling policies on a physics backend.
#include <memory>
#include <string>
#include <vector>

#include "engine/evaluation.hpp"
#include "engine/network.hpp"
#include "tasks/curling/curling_spec.hpp"

namespace serene::curling {

class Box2dSlice;
class SoaTables;

// soa: the hand-written physics (the default); box2d: the reference.
enum class Backend { soa, box2d };
Backend parse_backend(const std::string& name);  // throws std::invalid_argument
const char* backend_name(Backend backend);

struct CurlingSettings {
  int episode_steps = kEpisodeSteps;
  Backend backend = Backend::soa;
  int threads = 1;
};

class CurlingEvaluator : public BatchEvaluator {
 public:
  explicit CurlingEvaluator(const CurlingSettings& settings);
  ~CurlingEvaluator() override;

  const ProblemInfo& problem() const override { return problem_; }
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override;

 private:
  // The episode loop of both backends: a slice's tables take each env step
  // together, the controller batched over them, each table stepped on its own.
  template <class Tables>
  void run_slice(Tables& tables, const GenomeMatrix& genomes, std::size_t begin, Evaluations& out) const;

  CurlingSettings settings_;
  Controller controller_;
  ProblemInfo problem_;
  // One set of tables per slice of the batch, reused across batches.
  std::vector<std::unique_ptr<Box2dSlice>> box2d_slices_;
  std::vector<std::unique_ptr<SoaTables>> soa_slices_;
};

}  // namespace serene::curling
