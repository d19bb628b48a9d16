#pragma once
// Batch evaluation of Curling policies on a physics backend.
#include <memory>
#include <string>
#include <vector>

#include "engine/episode_runner.hpp"
#include "engine/evaluation.hpp"
#include "engine/named_values.hpp"
#include "tasks/curling/curling_spec.hpp"

namespace serene::curling {

class Box2dTile;
class SoaTables;

// soa: the hand-written physics (the default); box2d: the reference.
enum class Backend { soa, box2d };
extern const NamedValues<Backend> kBackends;  // --backend's names

struct CurlingSettings {
  int episode_steps = kEpisodeSteps;
  Backend backend = Backend::soa;
  int threads = 1;
  MathMode math = MathMode::exact;
  std::vector<RewardArea> reward_areas = kRewardAreas;  // a task file may move them
};

class CurlingEvaluator : public BatchEvaluator {
 public:
  explicit CurlingEvaluator(const CurlingSettings& settings);
  ~CurlingEvaluator() override;

  const ProblemInfo& problem() const override { return problem_; }
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override;

 private:
  // The scoring of both backends: where the ball came to rest.
  template <class Tables>
  void run(EpisodeRunner<Tables>& runner, const GenomeMatrix& genomes, Evaluations& out);

  Backend backend_;
  std::vector<RewardArea> reward_areas_;
  // One runner per backend, only the chosen one used; each keeps its tables
  // from batch to batch.
  EpisodeRunner<SoaTables> soa_;
  EpisodeRunner<Box2dTile> box2d_;
  ProblemInfo problem_;
};

}  // namespace serene::curling
