#pragma once
// Every number the SoA ant backend simulates with, read once from the compiled
// MJCF model (docs/tasks/antmaze.md, "The SoA backend"): the ant's bodies,
// joints, motors and collision geoms, the world's planes and boxes, the
// contact pairs with their resolved friction, margins and softness, and the
// options. MuJoCo parses the file; nothing of MuJoCo is called after this.
// A model feature the backend does not simulate is a std::runtime_error
// naming it, never a silent difference.
#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace serene::antmaze::soa {

constexpr int kDofs = 14;      // the free torso (6) and 8 hinges
constexpr int kPositions = 15; // the free joint's quaternion makes 7 of 6
constexpr int kMaxBodies = 16; // the ant's jointed bodies
constexpr int kMaxMotors = 16;

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // w, x, y, z
using Mat3 = std::array<double, 9>;  // row-major

// Soft-constraint parameters (MuJoCo's solref, solimp), already clamped as
// MuJoCo clamps them when it builds a row.
struct Softness {
  double stiffness = 0;  // K = 1 / (dmax^2 timeconst^2 dampratio^2)
  double damping = 0;    // B = 2 / (dmax timeconst)
  double imp_min = 0, imp_max = 0, width = 0, mid = 0, power = 0;  // solimp
  // The sigmoid's factors either side of mid, 1 / mid^(power - 1) and 1 / (1 - mid)^(power - 1).
  double below_mid_scale = 1, above_mid_scale = 1;
};

// A moving body of the ant, in MuJoCo's order (parents first). Body 0 is the
// torso, on the free joint; every other body hangs on its parent by one
// hinge. Bodies welded to their parent (the ant's four upper legs) are part
// of it: their mass and inertia are in its.
struct AntBody {
  int parent = -1;        // index into the ant's bodies; -1 for the torso
  Vec3 pos{};             // in the parent's frame
  Quat quat{1, 0, 0, 0};
  int dof = -1;           // the hinge's dof, -1 if welded to the parent (the torso: 0..5)
  int qpos = -1;          // the hinge's position in qpos
  Vec3 axis{};            // hinge axis and anchor, in the body's frame
  Vec3 anchor{};
  double qpos0 = 0;       // the hinge's reference angle
  double mass = 0;
  Vec3 ipos{};            // centre of mass, body frame
  std::array<double, 6> inertia{};  // about the centre of mass, body frame: xx yy zz xy xz yz
};

struct HingeLimit {
  int dof = 0;
  int qpos = 0;
  double lower = 0, upper = 0, margin = 0;
  double invweight = 0;  // dof_invweight0
  Softness softness;
};

struct Motor {
  int dof = 0;
  double gear = 0, gain = 0;  // force = gain ctrl, on the dof as gear force
  bool ctrl_limited = false;
  double ctrl_lower = 0, ctrl_upper = 0;
  bool force_limited = false;
  double force_lower = 0, force_upper = 0;
};

enum class AntShape { sphere, capsule };  // the torso's ellipsoid has equal radii: a sphere
enum class WorldShape { plane, box };

struct AntGeom {
  int body = 0;
  AntShape shape = AntShape::sphere;
  double radius = 0, half_length = 0;  // half_length: capsules only
  double bound = 0;                    // MuJoCo's bounding-sphere radius
  Vec3 pos{};                          // in the body's frame
  Vec3 axis{};                         // a capsule's axis (its frame's z), in the body's frame
  double invweight_translation = 0;    // MuJoCo's body_invweight0 of its own body, for contact softness
};

struct WorldGeom {
  WorldShape shape = WorldShape::plane;
  Vec3 pos{};
  Mat3 rot{};            // its frame in the world; a plane's normal is the third column
  Vec3 half_size{};      // boxes
  double bound = 0;
  double margin = 0;     // the largest margin of its pairs
};

// One ant geom against one world geom, with what MuJoCo resolves for it.
struct ContactPair {
  int ant_geom = 0, world_geom = 0;
  bool ant_first = false;       // MuJoCo orders a pair by geom type: the ant geom is geom1 before a box
  int condim = 3;               // 1 (frictionless) or 3
  double friction[2] = {1, 1};  // the tangential coefficients
  double margin = 0, gap = 0;
  Softness softness;
};

class SoaAntModel {
 public:
  // Reads `model` (compiled by AntModel). Throws std::runtime_error, naming
  // the feature, for anything the backend does not simulate.
  explicit SoaAntModel(const mjModel& model);

  double timestep = 0;
  Vec3 gravity{};
  double impratio = 1;
  std::vector<AntBody> bodies;
  std::array<double, kDofs> armature{}, damping{};
  std::array<double, kPositions> qpos0{};
  std::array<double, kDofs> dof_invweight{};
  std::array<int, kDofs> dof_body{};  // the ant body each dof moves
  std::vector<HingeLimit> limits;
  std::vector<Motor> motors;      // in the controller's output order
  std::vector<AntGeom> ant_geoms;
  std::vector<WorldGeom> world_geoms;
  std::vector<ContactPair> pairs;
  // Each world geom's pairs as bits (pair p is bit p % 64 of word p / 64; world
  // geom w's words from w * pair_words): the narrow phase visits only the
  // pairs of the world geoms near the ant.
  std::size_t pair_words = 0;
  std::vector<std::uint64_t> world_pair_bits;
};

}  // namespace serene::antmaze::soa
