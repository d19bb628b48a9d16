#pragma once
// The fast Curling backend: hand-written 2-D contact physics for exactly this
// scene. A set of tables is stored as structure of arrays (one entry per
// table, one array per state variable); each table is stepped on its own.
//
// The arm lives in joint space (q, dq): its two revolute joints hold exactly,
// so only the motors, the limits and the contacts are constraint rows, solved
// by sequential impulses with the arm's 2x2 mass matrix, the first sweeps
// followed by an exact solve on the active set they found. When the ball
// touches no link, the arm and the ball are solved apart (Box2D's islands),
// most steps in closed form. The ball is a free disc (x, y, spin). Box2D's
// semantics that decide where the ball ends are kept (slop, skin,
// restitution threshold, friction and restitution mixing, damping,
// Baumgarte), and its continuous collision too: a bullet that would
// sink deeper than 3 slops within a step is stopped at that depth and the
// impact solved against the struck link as a free body, as Box2D's
// time-of-impact sub-step does (its joints are not part of that sub-step).
//
// A step's phases, one file each: soa_touches (the contacts at the start),
// soa_islands (the velocity solve: soa_contact_solver, soa_active_set,
// soa_closed_forms), soa_position_correction, soa_time_of_impact.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace serene::curling {

// One table's full state, in the world frame (origin at the table's corner).
struct SoaTableState {
  double angle[2] = {0, 0};  // joint angles q0 (link 0 vs the wall), q1 (link 1 vs link 0)
  double speed[2] = {0, 0};  // joint speeds
  double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0, ball_spin = 0;
};

class SoaTables {
 public:
  explicit SoaTables(std::size_t count);

  std::size_t size() const { return q0_.size(); }
  // Every table back at the start, at rest.
  void reset();
  // [ball_x, ball_y (table frame, in float), angle_0, angle_1, speed_0, speed_1],
  // the speeds as Box2D reads them after an impact knocked a link back.
  void observe(std::size_t i, double* observation) const;
  // One env step of table i: motor speeds from the two actions.
  void step(std::size_t i, const double* actions);
  // Whether table i's last step left it exactly as it found it. Its
  // observation then stays the same, and so do a controller's actions: the
  // table is at rest for the rest of the episode.
  bool settled(std::size_t i) const { return settled_[i] != 0; }

  SoaTableState state(std::size_t i) const;
  // Places table i in a given state (scenario tests); contacts start cold.
  void set_state(std::size_t i, const SoaTableState& state);

 private:
  std::vector<double> q0_, q1_, dq0_, dq1_;
  std::vector<double> ball_x_, ball_y_, ball_vx_, ball_vy_, ball_spin_;
  // Joint-speed offsets Box2D reports after a time-of-impact knock-back.
  std::vector<double> knock0_, knock1_;
  // [table][warm-start block] (soa_warm_start.hpp): a step reads and rewrites one table's block.
  std::vector<double> warm_;
  // [table]: bit e set if warm_ entry e of its block may be nonzero.
  std::vector<std::uint64_t> warm_used_;
  // [table]: 1 once a step left the whole table as it found it, bit for
  // bit; every later step under the same motor speeds would too, so they are
  // skipped. [table][2]: the motor speeds of the table's last step.
  std::vector<unsigned char> settled_;
  std::vector<double> settled_motor_;
  // [table][pose cache] (soa_arm.hpp): the last pose computed.
  std::vector<double> pose_cache_;
};

}  // namespace serene::curling
