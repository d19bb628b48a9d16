#include "tasks/curling/soa_touches.hpp"

#include <algorithm>
#include <cmath>

#include "tasks/curling/soa_warm_start.hpp"

namespace serene::curling::soa {

Touches find_touches(const ArmPose& pose, double bx, double by, double* ball_link_separations) {
  Touches touches;
  for (int link = 0; link < 2; ++link) {
    Contact c;
    ball_link_separations[link] = ball_link_separation(pose, link, bx, by, c);
    if (ball_link_separations[link] < 0) touches.add(c, kBallLinkSlot + link, link);
  }
  const Corners corners = link1_corners(pose);
  for (int wall = 0; wall < kLinkWalls; ++wall) {
    // One test a wall for the four corners: link 1 is near one wall at a time.
    const Wall& w = kWalls[wall];
    double nearest = HUGE_VAL;
    for (int corner = 0; corner < 4; ++corner)
      nearest = std::min(nearest, along_normal(w, corners.x[corner], corners.y[corner]));
    if (nearest - w.offset - 2 * kSkin >= kLinkSpeculativeMargin) continue;
    for (int corner = 0; corner < 4; ++corner) {
      const Contact c = corner_wall_contact(corners, corner, wall);
      if (c.s < kLinkSpeculativeMargin) touches.add(c, kCornerSlot + 4 * wall + corner, Touches::kCorner);
    }
  }
  for (int wall = 0; wall < 4; ++wall) {
    const Contact c = ball_wall_contact(wall, bx, by);
    if (c.s < 0) touches.add(c, kBallWallSlot + wall, Touches::kWall);
  }
  return touches;
}

}  // namespace serene::curling::soa
