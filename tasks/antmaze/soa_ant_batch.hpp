#pragma once
// The SoA ant backend's batch: the states of a tile of ants as arrays over
// the batch (positions, velocities, the solver's warm starts), each ant
// stepped by MuJoCo's RK4 (four evaluations of the forward dynamics a
// physics step, docs/tasks/antmaze.md "The SoA backend"). The evaluator's
// batch interface (engine/episode_runner.hpp).
#include <memory>
#include <vector>

#include "tasks/antmaze/reset_noise.hpp"
#include "tasks/antmaze/soa_ant_solver.hpp"

namespace serene::antmaze::soa {

// One forward evaluation's scratch: the group's dynamics lane by lane; ant by
// ant, its pose and dynamics for its contacts (after a forward, the group's
// last ant's); each ant's rows and solve.
struct ForwardScratch {
  DynamicsLanes lanes;
  AntPose pose;
  AntSmooth smooth;
  std::vector<Contact> contacts;
  ConstraintRows rows[kLanes];
  SolverScratch solver[kLanes];
};

// One ant of a group stepped together: its state, its controls, its solver's
// warm start (MuJoCo's qacc_warmstart), and whether it is still sound.
struct AntInGroup {
  double* qpos = nullptr;
  double* qvel = nullptr;
  const double* ctrl = nullptr;
  double* warm = nullptr;
  bool ok = true;
};

// qacc of ants[0 .. count) (count <= kLanes) in their (qpos, qvel) under
// ctrl, warm-started from and saving to warm; qacc[l] has kDofs numbers.
// Normalises each qpos's quaternion in place. An ant whose solve meets a
// non-finite value gets ok = false.
void forward(const SoaAntModel& model, const AntTree& tree, AntInGroup* ants, int count, double* const qacc[],
             ForwardScratch& scratch);
// The same for one ant; false if its solve met a non-finite value.
bool forward(const SoaAntModel& model, const AntTree& tree, double* qpos, const double* qvel, const double* ctrl,
             double* warm, double* qacc, ForwardScratch& scratch);

// One physics step of RK4 (mj_step with integrator RK4) for ants[0 .. count):
// qpos, qvel advance by the model's timestep. An ant whose state becomes
// non-finite or huge (MuJoCo's 1e10, when MuJoCo would reset it) gets
// ok = false and keeps the state it had (its quaternion normalised).
void rk4_step(const SoaAntModel& model, const AntTree& tree, AntInGroup* ants, int count, ForwardScratch& scratch);
// The same for one ant; false if its state became non-finite or huge.
bool rk4_step(const SoaAntModel& model, const AntTree& tree, double* qpos, double* qvel, const double* ctrl,
              double* warm, ForwardScratch& scratch);

class SoaAntBatch {
 public:
  SoaAntBatch(std::shared_ptr<const SoaAntModel> model, std::size_t count, const ResetNoise* noise,
              int frame_skip);

  std::size_t size() const { return diverged_.size(); }
  // Every ant at qpos0 (plus the reset noise), at rest, no warm start.
  void reset();
  // qpos then qvel, the torso's x, y mapped to BD units.
  void observe(std::size_t i, double* observation) const;
  // ctrl = actions, then frame_skip physics steps. A diverged ant stays as it was.
  void step(std::size_t i, const double* actions);
  // step() for ants[0 .. count), ant ants[k]'s actions from actions + k *
  // motors, kLanes at a time (EpisodeRunner's step_together).
  void step_together(const std::size_t* ants, std::size_t count, const double* actions);
  bool settled(std::size_t i) const { return diverged_[i] != 0; }

  double torso_x(std::size_t i) const { return qpos_[i * kPositions]; }
  double torso_y(std::size_t i) const { return qpos_[i * kPositions + 1]; }
  bool diverged(std::size_t i) const { return diverged_[i] != 0; }
  const double* qpos(std::size_t i) const { return &qpos_[i * kPositions]; }
  const double* qvel(std::size_t i) const { return &qvel_[i * kDofs]; }
  // Places ant i in a given state (tests), no warm start.
  void set_state(std::size_t i, const double* qpos, const double* qvel);

 private:
  std::shared_ptr<const SoaAntModel> model_;
  AntTree tree_;
  const ResetNoise* noise_;
  int frame_skip_;
  std::vector<double> qpos_, qvel_, warm_;  // [ant][15], [ant][14], [ant][14]
  std::vector<unsigned char> diverged_;
  ForwardScratch scratch_;
};

}  // namespace serene::antmaze::soa
