#pragma once
// The curling scene in Box2D 2.4.1, built exactly as the original (docs/spec.md §2.2,
// tests/data/README.md): the reference backend. One world, reused across episodes.
#include <memory>

#include "tasks/curling/curling_spec.hpp"

class b2World;
class b2Body;
class b2RevoluteJoint;

namespace serene::curling {

class Box2dTable {
 public:
  Box2dTable();
  ~Box2dTable();
  Box2dTable(const Box2dTable&) = delete;
  Box2dTable& operator=(const Box2dTable&) = delete;

  // Ball and arm back at the start, at rest (dynamic bodies rebuilt).
  void reset();
  // [ball_x, ball_y (table frame, in float), angle_0, angle_1, speed_0, speed_1].
  void observe(double* observation) const;
  // One env step: motor speeds from the two actions, one world step.
  void step(const double* actions);

  // Scenario hooks (tests, agreement study): the ball's velocity [vx, vy,
  // spin], and placing it at a table-frame position with a velocity.
  void ball_velocity(double* velocity) const;
  void place_ball(double x, double y, double vx, double vy);

 private:
  void create_dynamic_bodies();

  std::unique_ptr<b2World> world_;
  b2Body* bottom_wall_ = nullptr;
  b2Body* ball_ = nullptr;
  b2Body* link0_ = nullptr;
  b2Body* link1_ = nullptr;
  b2RevoluteJoint* joint0_ = nullptr;  // bottom wall - link 0
  b2RevoluteJoint* joint1_ = nullptr;  // link 0 - link 1
};

}  // namespace serene::curling
