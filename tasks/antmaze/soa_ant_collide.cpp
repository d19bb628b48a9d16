#include "tasks/antmaze/soa_ant_collide.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "tasks/antmaze/soa_ant_math.hpp"

namespace serene::antmaze::soa {

namespace {

// One sphere's contact before the frame's tangents: point, normal, distance.
struct Touch {
  Vec3 pos, normal;
  double dist;
};

// Sphere against plane: the normal is the plane's; the point halfway into the overlap.
bool plane_sphere(const WorldGeom& plane, const Vec3& centre, double radius, double margin, Touch& touch) {
  const Vec3 normal = column(plane.rot, 2);
  const double centre_distance = dot(sub(centre, plane.pos), normal);
  if (centre_distance > margin + radius) return false;
  touch.dist = centre_distance - radius;
  touch.normal = normal;
  touch.pos = add(centre, scale(normal, -touch.dist / 2 - radius));
  return true;
}

// Sphere against box, in the box's frame: towards the box's nearest point,
// or out of its nearest face when the centre is inside (then MuJoCo's depth
// is the radius).
bool sphere_box(const Vec3& centre, double radius, const WorldGeom& box, double margin, Touch& touch) {
  const Vec3& size = box.half_size;
  const Vec3 local = rotate_back(box.rot, sub(centre, box.pos));
  Vec3 clamped = local;
  for (int k = 0; k < 3; ++k) clamped[k] = std::clamp(local[k], -size[k], size[k]);
  Vec3 towards = sub(clamped, local);
  const double distance = normalize(towards);
  if (distance - radius > margin) return false;
  Vec3 pos, normal;
  if (distance <= kMinValue) {
    double closest = 2 * (size[0] + size[1] + size[2]);
    int face = 0;
    for (int i = 0; i < 6; ++i) {
      const double gap = std::fabs((i % 2 ? 1 : -1) * size[i / 2] - local[i / 2]);
      if (closest > gap) {
        closest = gap;
        face = i;
      }
    }
    normal = {0, 0, 0};
    normal[face / 2] = face % 2 ? -1 : 1;
    pos = add(local, scale(normal, (radius - closest) / 2));
  } else {
    const Vec3 deepest = add(local, scale(towards, radius));
    pos = scale(add(clamped, deepest), 0.5);
    normal = towards;
  }
  touch.pos = add(rotate(box.rot, pos), box.pos);
  touch.normal = rotate(box.rot, normal);
  touch.dist = distance - radius;
  return true;
}

// Squared distance from the box (half sizes `size`, at the origin) of c + t a.
double box_distance2(const Vec3& c, const Vec3& a, const Vec3& size, double t) {
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const double outside = std::fabs(c[k] + t * a[k]) - size[k];
    if (outside > 0) sum += outside * outside;
  }
  return sum;
}

// The parameter t in [-1, 1] of the point of the segment c + t a nearest to
// the box: the squared distance is convex and quadratic between the
// parameters where a coordinate crosses a face, so the minimum is at one of
// those or at a piece's stationary point. A segment that enters the box is
// taken at an end inside it, the first end first, as MuJoCo's capsule-box
// takes it; or, with both ends out, in the middle of its part inside.
double nearest_on_segment(const Vec3& c, const Vec3& a, const Vec3& size) {
  double breaks[8];
  int count = 0;
  breaks[count++] = -1;
  breaks[count++] = 1;
  for (int k = 0; k < 3; ++k)
    if (a[k] != 0)
      for (double face : {-size[k], size[k]}) {
        const double t = (face - c[k]) / a[k];
        if (t > -1 && t < 1) breaks[count++] = t;
      }
  for (int i = 1; i < count; ++i)  // insertion sort of at most 8
    for (int j = i; j > 0 && breaks[j] < breaks[j - 1]; --j) std::swap(breaks[j], breaks[j - 1]);
  double best_t = -1, best = box_distance2(c, a, size, -1);
  double inside_from = 2, inside_to = -2;
  const auto consider = [&](double t) {
    const double d = box_distance2(c, a, size, t);
    if (d == 0) inside_from = std::min(inside_from, t), inside_to = std::max(inside_to, t);
    if (d < best) best = d, best_t = t;
  };
  for (int i = 0; i < count; ++i) consider(breaks[i]);
  for (int i = 0; i + 1 < count; ++i) {
    // On this piece the outside coordinates are fixed: d = sum (c_k + t a_k - s_k sign)^2.
    const double middle = 0.5 * (breaks[i] + breaks[i + 1]);
    double slope = 0, curvature = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = c[k] + middle * a[k];
      if (std::fabs(x) <= size[k]) continue;
      const double face = x > 0 ? size[k] : -size[k];
      slope += a[k] * (c[k] - face);
      curvature += a[k] * a[k];
    }
    if (curvature > 0) {
      const double t = -slope / curvature;
      if (t > breaks[i] && t < breaks[i + 1]) consider(t);
    } else {
      consider(middle);
    }
  }
  if (best > 0) return best_t;
  if (inside_from == -1) return -1;
  if (inside_to == 1) return 1;
  return 0.5 * (inside_from + inside_to);
}

void add_contact(const Touch& touch, const Vec3& hint, int pair, std::vector<Contact>& contacts) {
  Contact contact;
  contact.pos = touch.pos;
  contact.dist = touch.dist;
  contact.pair = pair;
  complete_frame(touch.normal, hint, contact.frame);
  contacts.push_back(contact);
}

}  // namespace

void complete_frame(const Vec3& normal, const Vec3& hint, Vec3 frame[3]) {
  frame[0] = normal;
  normalize(frame[0]);
  Vec3 y = hint;
  if (norm(y) < 0.5) y = frame[0][1] < 0.5 && frame[0][1] > -0.5 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
  y = sub(y, scale(frame[0], dot(frame[0], y)));
  normalize(y);
  frame[1] = y;
  frame[2] = cross(frame[0], y);
}

void collide(const SoaAntModel& model, const AntPose& pose, std::vector<Contact>& contacts) {
  contacts.clear();
  // A sphere about the torso that holds every geom of the ant: a world geom
  // beyond it (and its margin) has no contact with any of them.
  const Vec3& torso = pose.torso;
  double reach2 = 0, bound = 0;
  for (std::size_t g = 0; g < model.ant_geoms.size(); ++g) {
    const Vec3 d = sub(pose.geom_pos[g], torso);
    reach2 = std::max(reach2, dot(d, d));
    bound = std::max(bound, model.ant_geoms[g].bound);
  }
  const double reach = std::sqrt(reach2) + bound;
  bool near[64];
  const std::size_t worlds = std::min<std::size_t>(model.world_geoms.size(), 64);
  for (std::size_t w = 0; w < worlds; ++w) {
    const WorldGeom& world = model.world_geoms[w];
    if (world.shape == WorldShape::plane) {
      near[w] = dot(sub(torso, world.pos), column(world.rot, 2)) <= reach + world.margin;
    } else {
      const double limit = reach + world.bound + world.margin;
      const Vec3 d = sub(torso, world.pos);
      near[w] = dot(d, d) <= limit * limit;
    }
  }
  const Vec3 none = {0, 0, 0};
  const auto collide_pair = [&](int p) {
    const ContactPair& pair = model.pairs[p];
    const AntGeom& geom = model.ant_geoms[pair.ant_geom];
    const WorldGeom& world = model.world_geoms[pair.world_geom];
    const Vec3& centre = pose.geom_pos[pair.ant_geom];
    const double include = pair.margin - pair.gap;
    const auto keep = [&](const Touch& touch, const Vec3& hint) {
      if (touch.dist < include) add_contact(touch, hint, p, contacts);
    };
    Touch touch;
    if (world.shape == WorldShape::plane) {
      if (dot(sub(centre, world.pos), column(world.rot, 2)) > pair.margin + geom.bound) return;
      if (geom.shape == AntShape::sphere) {
        if (plane_sphere(world, centre, geom.radius, pair.margin, touch)) keep(touch, none);
      } else {
        const Vec3 axis = pose.geom_axis[pair.ant_geom];
        const Vec3 half = scale(axis, geom.half_length);
        if (plane_sphere(world, add(centre, half), geom.radius, pair.margin, touch)) keep(touch, axis);
        if (plane_sphere(world, sub(centre, half), geom.radius, pair.margin, touch)) keep(touch, axis);
      }
      return;
    }
    const Vec3 apart = sub(centre, world.pos);
    const double limit = geom.bound + world.bound + pair.margin;
    if (dot(apart, apart) > limit * limit) return;
    if (geom.shape == AntShape::sphere) {
      if (sphere_box(centre, geom.radius, world, pair.margin, touch)) keep(touch, none);
      return;
    }
    // A capsule against a box: the sphere at its point nearest the box, and
    // the sphere at its other end when that one touches too (a capsule
    // lying along a face), see docs/tasks/antmaze.md.
    const Vec3 axis = pose.geom_axis[pair.ant_geom];
    const Vec3 half = scale(axis, geom.half_length);
    const Vec3 local_centre = rotate_back(world.rot, sub(centre, world.pos));
    const double t = nearest_on_segment(local_centre, rotate_back(world.rot, half), world.half_size);
    if (!sphere_box(add(centre, scale(half, t)), geom.radius, world, pair.margin, touch)) return;
    keep(touch, none);
    // The other end too, unless the nearest point's centre is inside the box (that one contact, as MuJoCo).
    if ((t == 1 || t == -1) && touch.dist > -geom.radius &&
        sphere_box(sub(centre, scale(half, t)), geom.radius, world, pair.margin, touch))
      keep(touch, none);
  };
  // The pairs of the near world geoms, in the model's order (the rows' order
  // follows it), 64 a word of the model's bit sets.
  const std::size_t words = model.pair_words;
  for (std::size_t k = 0; k < words; ++k) {
    std::uint64_t candidates = 0;
    for (std::size_t w = 0; w < model.world_geoms.size(); ++w)
      if (w >= 64 || near[w]) candidates |= model.world_pair_bits[w * words + k];
    for (; candidates != 0; candidates &= candidates - 1)
      collide_pair(static_cast<int>(64 * k) + __builtin_ctzll(candidates));
  }
}

}  // namespace serene::antmaze::soa
