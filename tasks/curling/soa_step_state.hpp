#pragma once
// One table's state while a step works on it: the velocities the step
// solves for, and the positions they move.

namespace serene::curling::soa {

// Joint speeds and the ball's velocity and spin.
struct Velocity {
  double dq[2];
  double vx, vy, spin;
};

// Joint angles, velocities and the ball's centre.
struct Table {
  double q[2];
  Velocity v;
  double bx, by;
};

}  // namespace serene::curling::soa
