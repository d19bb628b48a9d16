#include "tasks/antmaze/soa_ant_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tasks/antmaze/soa_ant_math.hpp"

namespace serene::antmaze::soa {

namespace {

constexpr int kMaxNewtonIterations = 100;  // MuJoCo's default; a few suffice

// J v over the row's dofs only.
double path_dot(const DofPath& path, const double* row, const double* v) {
  double sum = 0;
  for (int p = 0; p < path.hinge_count; ++p) sum += row[path.hinges[p]] * v[path.hinges[p]];
  for_torso(path.torso, [&](int j) { sum += row[j] * v[j]; });
  return sum;
}

void add_row(ConstraintRows& rows, const double* jacobian, const DofPath& dofs, const double* qvel,
             const Softness& softness, double imp, double pos, double margin, double regularisation) {
  const double velocity = path_dot(dofs, jacobian, qvel);
  rows.jacobian.insert(rows.jacobian.end(), jacobian, jacobian + kDofs);
  rows.dofs.push_back(&dofs);
  rows.aref.push_back(-softness.damping * velocity - softness.stiffness * imp * (pos - margin));
  rows.weight.push_back(1 / regularisation);
  ++rows.count;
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
    y = 1 / std::pow(s.mid, s.power - 1) * std::pow(x, s.power);
  } else {
    y = 1 - 1 / std::pow(1 - s.mid, s.power - 1) * std::pow(1 - x, s.power);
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
      for (int p = 0; p < dofs.hinge_count; ++p) f(dofs.hinges[p]);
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

int solve_constraints(const AntTree& tree, const AntSmooth& smooth, const ConstraintRows& rows, const double* warm,
                      double* qacc, SolverScratch& s) {
  const int n = rows.count;
  if (n == 0) {
    smooth_acceleration(tree, smooth, qacc);
    return 0;
  }
  s.jar.resize(n);
  s.direction_rows.resize(n);
  s.breaks.resize(n);
  s.order.resize(n);
  s.active.resize(n);
  const auto row = [&](int i) { return rows.jacobian.data() + static_cast<std::size_t>(i) * kDofs; };
  const auto row_dot = [&](int i, const double* v) { return path_dot(*rows.dofs[i], row(i), v); };
  std::copy_n(warm, kDofs, qacc);
  for (int i = 0; i < n; ++i) s.jar[i] = row_dot(i, qacc) - rows.aref[i];

  DofMatrix hessian;
  double gradient[kDofs], direction[kDofs], mass_qacc[kDofs], mass_direction[kDofs];
  tree_multiply(tree, smooth.mass, qacc, mass_qacc);
  for (int iteration = 1; iteration <= kMaxNewtonIterations; ++iteration) {
    // Gradient M a - f + J' D jar and Hessian M + J' D J on the rows active now (J a < aref).
    for (int k = 0; k < kDofs; ++k) gradient[k] = mass_qacc[k] - smooth.force[k];
    hessian = smooth.mass;
    for (int r = 0; r < n; ++r) {
      s.active[r] = s.jar[r] < 0;
      if (!s.active[r]) continue;
      // The lower triangle's entries (a, b) of the row's dofs, b an ancestor of a or a itself.
      const double* j = row(r);
      const DofPath& path = *rows.dofs[r];
      const double w = rows.weight[r], wjar = w * s.jar[r];
      for (int p = 0; p < path.hinge_count; ++p) {
        const int a = path.hinges[p];
        double* h = &hessian[a * kDofs];
        const double wa = w * j[a];
        gradient[a] += wjar * j[a];
        for (int q = p; q < path.hinge_count; ++q) h[path.hinges[q]] += wa * j[path.hinges[q]];
        for_torso(path.torso, [&](int b) { h[b] += wa * j[b]; });
      }
      for (int a = 0; a < path.torso; ++a) {
        double* h = &hessian[a * kDofs];
        const double wa = w * j[a];
        gradient[a] += wjar * j[a];
        for (int b = 0; b <= a; ++b) h[b] += wa * j[b];
      }
    }
    tree_factor(tree, hessian);
    tree_solve(tree, hessian, gradient, direction);
    for (double& d : direction) d = -d;
    if (!std::isfinite(direction[0] + direction[kDofs - 1])) return -1;

    // Exact line search: cost'(alpha) is piecewise linear and nondecreasing,
    // kinked where a row's J a - aref crosses 0.
    tree_multiply(tree, smooth.mass, direction, mass_direction);
    double slope = 0, curvature = 0;
    for (int k = 0; k < kDofs; ++k) {
      slope += direction[k] * gradient[k];
      curvature += direction[k] * mass_direction[k];
    }
    int kinks = 0;
    for (int r = 0; r < n; ++r) {
      const double jd = row_dot(r, direction);
      s.direction_rows[r] = jd;
      if (s.active[r]) curvature += rows.weight[r] * jd * jd;
      // A row changes state at alpha = -jar / jd > 0.
      if (jd != 0 && (s.active[r] ? jd > 0 : jd < 0)) {
        s.breaks[r] = -s.jar[r] / jd;
        s.order[kinks++] = r;
      }
    }
    std::sort(s.order.begin(), s.order.begin() + kinks, [&](int a, int b) { return s.breaks[a] < s.breaks[b]; });
    double alpha = 0;
    bool crossed = false;
    for (int k = 0;; ++k) {
      // On this piece cost'(a) = slope + curvature a.
      const double root = curvature > 0 ? -slope / curvature : 0;
      if (k == kinks || root <= s.breaks[s.order[k]]) {
        alpha = root;
        break;
      }
      // Past the kink the row's term w jd (jar + jd a) joins or leaves cost'.
      const int r = s.order[k];
      const double jd = s.direction_rows[r], w = rows.weight[r], sign = s.active[r] ? -1 : 1;
      slope += sign * w * jd * s.jar[r];
      curvature += sign * w * jd * jd;
      crossed = true;
    }
    if (!std::isfinite(alpha)) return -1;
    for (int k = 0; k < kDofs; ++k) {
      qacc[k] += alpha * direction[k];
      mass_qacc[k] += alpha * mass_direction[k];
    }
    for (int r = 0; r < n; ++r) s.jar[r] += alpha * s.direction_rows[r];
    if (!crossed) return iteration;  // the Newton step stayed on its piece: the minimum
  }
  return kMaxNewtonIterations;
}

}  // namespace serene::antmaze::soa
