#include "tasks/antmaze/soa_ant_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "tasks/antmaze/soa_ant_math.hpp"

namespace serene::antmaze::soa {

namespace {

constexpr int kMaxNewtonIterations = 100;  // MuJoCo's default; a few suffice

// J v over the row's dofs only.
double path_dot(const DofPath& path, const double* row, const double* v) {
  double sum = 0;
  const auto term = [&](int j) { sum += row[j] * v[j]; };
  for_hinges(path, term);
  for_torso(path.torso, term);
  return sum;
}

void add_row(ConstraintRows& rows, const double* jacobian, const DofPath& dofs, const double* qvel,
             const Softness& softness, double imp, double pos, double margin, double regularisation) {
  const double velocity = path_dot(dofs, jacobian, qvel);
  ConstraintRow& row = rows.add();
  std::copy_n(jacobian, kDofs, row.jacobian);
  row.dofs = &dofs;
  row.aref = -softness.damping * velocity - softness.stiffness * imp * (pos - margin);
  row.weight = 1 / regularisation;
}

// (1 - d) / d times MuJoCo's approximate inverse inertia of the row.
double regularisation(double imp, double inverse_inertia) {
  return std::max(kMinValue, (1 - imp) * inverse_inertia / imp);
}

}  // namespace

double impedance(const Softness& s, double pos, double margin) {
  if (s.imp_min == s.imp_max || s.width <= kMinValue) return 0.5 * (s.imp_min + s.imp_max);
  double x = (pos - margin) / s.width;
  if (x < 0) x = -x;
  if (x >= 1 || x <= 0) return x >= 1 ? s.imp_max : s.imp_min;
  double y;
  if (s.power == 1) {
    y = x;
  } else if (x <= s.mid) {
    y = s.below_mid_scale * std::pow(x, s.power);
  } else {
    y = 1 - s.above_mid_scale * std::pow(1 - x, s.power);
  }
  return s.imp_min + y * (s.imp_max - s.imp_min);
}

void build_rows(const SoaAntModel& model, const AntSmooth& smooth, const AntTree& tree, const double* qpos,
                const double* qvel, const std::vector<Contact>& contacts, ConstraintRows& rows) {
  rows.clear();
  double row[kDofs];
  for (const HingeLimit& limit : model.limits) {
    const double q = qpos[limit.qpos];
    for (int side = -1; side <= 1; side += 2) {
      const double dist = side * ((side < 0 ? limit.lower : limit.upper) - q);
      if (!(dist < limit.margin)) continue;
      std::fill(row, row + kDofs, 0.0);
      row[limit.dof] = -side;
      const double imp = impedance(limit.softness, dist, limit.margin);
      add_row(rows, row, tree.alone[limit.dof], qvel, limit.softness, imp, dist, limit.margin,
              regularisation(imp, limit.invweight));
    }
  }
  double point[3 * kDofs], frame_rows[3][kDofs] = {};
  std::fill(row, row + kDofs, 0.0);
  for (const Contact& contact : contacts) {
    const ContactPair& pair = model.pairs[contact.pair];
    const int body = model.ant_geoms[pair.ant_geom].body;
    const DofPath& dofs = tree.moving[body];
    point_jacobian(tree, smooth, body, contact.pos, point);
    // Rows of frame (J_geom2 - J_geom1): the world does not move.
    // Only the path's entries: the others are 0 in every row (point's, row's and frame_rows' stay so).
    const double sign = pair.ant_first ? -1 : 1;
    const auto on_path = [&](const auto& f) {
      for_hinges(dofs, f);
      for_torso(dofs.torso, f);
    };
    on_path([&](int k) {
      for (int r = 0; r < 3; ++r)
        frame_rows[r][k] = sign * (contact.frame[r][0] * point[k] + contact.frame[r][1] * point[kDofs + k] +
                                   contact.frame[r][2] * point[2 * kDofs + k]);
    });
    const double margin = pair.margin - pair.gap;
    const double imp = impedance(pair.softness, contact.dist, margin);
    const double translation = model.ant_geoms[pair.ant_geom].invweight_translation;
    if (pair.condim == 1) {
      add_row(rows, frame_rows[0], dofs, qvel, pair.softness, imp, contact.dist, margin,
              regularisation(imp, translation));
    } else {
      // Pyramid edges n +- mu_k t_k, all with MuJoCo's common R: 2 mu^2 R_0,
      // mu = friction_0 / sqrt(impratio), R_0 the first edge's.
      const double first = regularisation(imp, translation * (1 + pair.friction[0] * pair.friction[0]));
      const double mu2 = pair.friction[0] * pair.friction[0] / model.impratio;
      for (int k = 0; k < 2; ++k)
        for (double direction : {1.0, -1.0}) {
          on_path([&](int j) { row[j] = frame_rows[0][j] + direction * pair.friction[k] * frame_rows[1 + k][j]; });
          add_row(rows, row, dofs, qvel, pair.softness, imp, contact.dist, margin, 2 * mu2 * first);
          on_path([&](int j) { row[j] = 0; });
        }
    }
    on_path([&](int j) { frame_rows[0][j] = frame_rows[1][j] = frame_rows[2][j] = 0; });
  }
}

namespace {

// One ant's Newton iterations around the shared factor and solves: the
// gradient M a - f + J' D jar and the Hessian's rows on the rows active now
// (J a < aref); then, given the Newton direction, the exact line search.
class AntNewton {
 public:
  AntNewton(const DynamicsLanes& lanes, int lane, const ConstraintRows& rows, const double* warm, double* qacc,
            SolverScratch& s)
      : lanes_(lanes), lane_(lane), rows_(rows), qacc_(qacc), s_(s) {
    const int n = rows.count;
    s.jar.resize(n);
    s.direction_rows.resize(n);
    s.breaks.resize(n);
    s.order.resize(n);
    s.active.resize(n);
    std::copy_n(warm, kDofs, qacc);
    for (int i = 0; i < n; ++i) s.jar[i] = row_dot(i, qacc) - rows[i].aref;
  }

  // The ant's gradient, and its rows' terms added to lane l of the Hessian (M there already).
  void gradient_and_hessian(std::array<Lanes, kDofs * kDofs>& hessian, Lanes* gradient_lanes) {
    const int l = lane_;
    for (int k = 0; k < kDofs; ++k) gradient_[k] = mass_qacc_[k] - lanes_.force[k][l];
    for (int r = 0; r < rows_.count; ++r) {
      s_.active[r] = s_.jar[r] < 0;
      if (!s_.active[r]) continue;
      // The lower triangle's entries (a, b) of the row's dofs, b an ancestor of a or a itself.
      const double* j = rows_[r].jacobian;
      const DofPath& path = *rows_[r].dofs;
      const double w = rows_[r].weight, wjar = w * s_.jar[r];
      for (int p = 0; p < path.hinge_count; ++p) {
        const int a = path.hinges[p];
        Lanes* h = &hessian[a * kDofs];
        const double wa = w * j[a];
        gradient_[a] += wjar * j[a];
        for (int q = p; q < path.hinge_count; ++q) h[path.hinges[q]][l] += wa * j[path.hinges[q]];
        for_torso(path.torso, [&](int b) { h[b][l] += wa * j[b]; });
      }
      for (int a = 0; a < path.torso; ++a) {
        Lanes* h = &hessian[a * kDofs];
        const double wa = w * j[a];
        gradient_[a] += wjar * j[a];
        for (int b = 0; b <= a; ++b) h[b][l] += wa * j[b];
      }
    }
    for (int k = 0; k < kDofs; ++k) gradient_lanes[k][l] = gradient_[k];
  }
  double* mass_qacc() { return mass_qacc_; }

  // Along the direction d (M d given): the exact line search. False if it met a
  // non-finite value; done() once the step stayed on its piece (the minimum).
  bool search(const double* direction, const double* mass_direction) {
    const int n = rows_.count;
    // cost'(alpha) is piecewise linear and nondecreasing, kinked where a row's J a - aref crosses 0.
    double slope = 0, curvature = 0;
    for (int k = 0; k < kDofs; ++k) {
      slope += direction[k] * gradient_[k];
      curvature += direction[k] * mass_direction[k];
    }
    int kinks = 0;
    for (int r = 0; r < n; ++r) {
      const double jd = row_dot(r, direction);
      s_.direction_rows[r] = jd;
      if (s_.active[r]) curvature += rows_[r].weight * jd * jd;
      // A row changes state at alpha = -jar / jd > 0.
      if (jd != 0 && (s_.active[r] ? jd > 0 : jd < 0)) {
        s_.breaks[r] = -s_.jar[r] / jd;
        s_.order[kinks++] = r;
      }
    }
    std::sort(s_.order.begin(), s_.order.begin() + kinks, [&](int a, int b) { return s_.breaks[a] < s_.breaks[b]; });
    double alpha = 0;
    bool crossed = false;
    for (int k = 0;; ++k) {
      // On this piece cost'(a) = slope + curvature a.
      const double root = curvature > 0 ? -slope / curvature : 0;
      if (k == kinks || root <= s_.breaks[s_.order[k]]) {
        alpha = root;
        break;
      }
      // Past the kink the row's term w jd (jar + jd a) joins or leaves cost'.
      const int r = s_.order[k];
      const double jd = s_.direction_rows[r], w = rows_[r].weight, sign = s_.active[r] ? -1 : 1;
      slope += sign * w * jd * s_.jar[r];
      curvature += sign * w * jd * jd;
      crossed = true;
    }
    if (!std::isfinite(alpha)) return false;
    for (int k = 0; k < kDofs; ++k) {
      qacc_[k] += alpha * direction[k];
      mass_qacc_[k] += alpha * mass_direction[k];
    }
    for (int r = 0; r < n; ++r) s_.jar[r] += alpha * s_.direction_rows[r];
    done_ = !crossed;
    return true;
  }
  bool done() const { return done_; }

 private:
  double row_dot(int i, const double* v) const { return path_dot(*rows_[i].dofs, rows_[i].jacobian, v); }

  const DynamicsLanes& lanes_;
  int lane_;
  const ConstraintRows& rows_;
  double* qacc_;
  SolverScratch& s_;
  double gradient_[kDofs];
  double mass_qacc_[kDofs];
  bool done_ = false;
};

}  // namespace

void solve_constraints(const AntTree& tree, const DynamicsLanes& lanes, int count, const ConstraintRows* rows,
                       const double* const warm[], double* const qacc[], int* iterations, SolverScratch* scratch) {
  std::optional<AntNewton> ants[kLanes];
  Lanes vector[kDofs], product[kDofs];
  // M a, lane by lane, from each ant's start.
  for (int k = 0; k < kDofs; ++k) vector[k] = 0.0;
  int solving = 0;
  for (int l = 0; l < count; ++l) {
    iterations[l] = 0;
    if (rows[l].count == 0) {
      smooth_acceleration(tree, lanes, l, qacc[l]);
      continue;
    }
    ants[l].emplace(lanes, l, rows[l], warm[l], qacc[l], scratch[l]);
    for (int k = 0; k < kDofs; ++k) vector[k][l] = qacc[l][k];
    ++solving;
  }
  if (solving == 0) return;
  tree_multiply(tree, lanes.mass, vector, product);
  for (int l = 0; l < count; ++l)
    if (ants[l])
      for (int k = 0; k < kDofs; ++k) ants[l]->mass_qacc()[k] = product[k][l];

  std::array<Lanes, kDofs * kDofs> hessian;
  for (int iteration = 1; iteration <= kMaxNewtonIterations && solving > 0; ++iteration) {
    hessian = lanes.mass;
    for (int k = 0; k < kDofs; ++k) vector[k] = 0.0;
    for (int l = 0; l < count; ++l)
      if (ants[l]) ants[l]->gradient_and_hessian(hessian, vector);
    tree_factor(tree, hessian);
    tree_solve(tree, hessian, vector, product);
    for (int k = 0; k < kDofs; ++k) vector[k] = -product[k];  // the Newton directions
    tree_multiply(tree, lanes.mass, vector, product);
    for (int l = 0; l < count; ++l) {
      if (!ants[l]) continue;
      double direction[kDofs], mass_direction[kDofs];
      for (int k = 0; k < kDofs; ++k) {
        direction[k] = vector[k][l];
        mass_direction[k] = product[k][l];
      }
      iterations[l] = iteration;
      if (!std::isfinite(direction[0] + direction[kDofs - 1]) || !ants[l]->search(direction, mass_direction)) {
        iterations[l] = -1;
      } else if (!ants[l]->done()) {
        continue;
      }
      ants[l].reset();
      --solving;
    }
  }
}

}  // namespace serene::antmaze::soa
