#pragma once
// The model's predefined contact pairs in the order MuJoCo's broadphase
// would find them, so that a model with collision="predefined" gives the
// broadphase's contacts in its order: the same doubles (assets/ant_maze.xml).
#include <mujoco/mujoco.h>

namespace serene::antmaze {

// MuJoCo's compiler sorts the pairs by body pair with an unstable sort; this
// puts them in the broadphase's order: by body pair, then by the first
// body's geom, then by the second's.
void order_pairs_like_the_broadphase(mjModel& model);

}  // namespace serene::antmaze
