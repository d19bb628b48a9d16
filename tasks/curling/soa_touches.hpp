#pragma once
// The contacts touching at the start of a step (Box2D's manifolds): the ball
// against a link or a wall, link 1's corners near a wall. They are found
// before any row is built: without them the joints alone decide the step.
#include "tasks/curling/soa_arm.hpp"
#include "tasks/curling/soa_collide.hpp"

namespace serene::curling::soa {

// In the order their rows are built: ball-link, link 1 corner-wall, ball-wall.
struct Touches {
  static constexpr int kCorner = 2, kWall = -1;  // body: link 0 or 1 (ball-link), a corner, a wall (ball)
  struct Touch {
    Contact c;
    int slot;
    int body;
  };
  Touch list[2 + 3 * 4 + 4];
  int count = 0;
  unsigned slots = 0;  // bit `slot` for each
  void add(const Contact& c, int slot, int body) {
    list[count++] = {c, slot, body};
    slots |= 1u << slot;
  }
  // The touch in `slot`, which must be one of them.
  const Touch& at(int slot) const {
    int k = 0;
    while (list[k].slot != slot) ++k;
    return list[k];
  }
};

// The touches of the ball at (bx, by) and the arm at `pose`; also the ball's
// separation from each link (through the broad phase), which the step's
// time of impact starts from.
Touches find_touches(const ArmPose& pose, double bx, double by, double* ball_link_separations);

}  // namespace serene::curling::soa
