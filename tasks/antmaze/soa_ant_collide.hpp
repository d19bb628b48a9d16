#pragma once
// The narrow phase of one ant against the world (docs/tasks/antmaze.md, "The
// SoA backend"): closed forms for a sphere or a capsule against a plane or a
// box. Each contact carries MuJoCo's frame (normal from geom1 to geom2, then
// two tangents), its point and its signed distance; only contacts closer than
// the pair's margin minus gap are kept, as MuJoCo includes them.
#include <vector>

#include "tasks/antmaze/soa_ant_dynamics.hpp"

namespace serene::antmaze::soa {

struct Contact {
  Vec3 pos{};
  Vec3 frame[3]{};  // normal, tangent 1, tangent 2
  double dist = 0;
  int pair = 0;
};

// Every contact of the ant in `pose`, appended to `contacts` (cleared first).
void collide(const SoaAntModel& model, const AntPose& pose, std::vector<Contact>& contacts);

// MuJoCo's contact frame: the normal normalised; the first tangent from
// `hint` made orthogonal to it, or from (0, 1, 0) or (0, 0, 1) when the hint
// is shorter than 0.5; the second their cross product.
void complete_frame(const Vec3& normal, const Vec3& hint, Vec3 frame[3]);

}  // namespace serene::antmaze::soa
