#include "tasks/curling/soa_active_set.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "tasks/curling/soa_contact_solver.hpp"

namespace serene::curling::soa {

namespace {

// The largest active set solved exactly.
constexpr int kMaxExactRows = 8;

// The free rows of an exact step: their Jacobians j, their velocity changes
// per unit impulse w (a following friction row's included), the velocity
// they lack (rhs) and their impulses.
struct FreeRows {
  double j[kMaxExactRows][5], w[kMaxExactRows][5];
  double rhs[kMaxExactRows], impulse[kMaxExactRows];

  // impulse += the solution of A delta = rhs, A[e][c] = j[e] . w[c], by
  // Gaussian elimination with partial pivoting; false if A is singular. The
  // size is a template argument so that the tiny loops unroll.
  template <int N>
  bool solve() {
    double a[N][N + 1];
    for (int c = 0; c < N; ++c)
      for (int e = 0; e < N; ++e)
        a[e][c] = j[e][0] * w[c][0] + j[e][1] * w[c][1] + j[e][2] * w[c][2] + j[e][3] * w[c][3] + j[e][4] * w[c][4];
    for (int e = 0; e < N; ++e) {
      a[e][N] = rhs[e];
      // Redundant rows (two corners flat on a wall) make A singular; a
      // tiny ridge picks one of the equivalent impulse splits.
      a[e][e] *= 1.0 + 1e-9;
    }
    // One division a pivot: the back substitution's chain then multiplies.
    double inverse_pivot[N];
    for (int c = 0; c < N; ++c) {
      int pivot = c;
      for (int e = c + 1; e < N; ++e)
        if (std::abs(a[e][c]) > std::abs(a[pivot][c])) pivot = e;
      if (!(std::abs(a[pivot][c]) > 1e-300)) return false;
      if (pivot != c)
        for (int k = c; k <= N; ++k) std::swap(a[c][k], a[pivot][k]);
      inverse_pivot[c] = 1.0 / a[c][c];
      for (int e = c + 1; e < N; ++e) {
        const double factor = a[e][c] * inverse_pivot[c];
        for (int k = c; k <= N; ++k) a[e][k] -= factor * a[c][k];
      }
    }
    double solved[N];
    for (int c = N - 1; c >= 0; --c) {
      double sum = a[c][N];
      for (int k = c + 1; k < N; ++k) sum -= a[c][k] * (solved[k] - impulse[k]);
      solved[c] = impulse[c] + sum * inverse_pivot[c];
    }
    for (int c = 0; c < N; ++c) impulse[c] = solved[c];
    return true;
  }

  bool solve(int n) {
    switch (n) {
      case 1: return solve<1>();
      case 2: return solve<2>();
      case 3: return solve<3>();
      case 4: return solve<4>();
      case 5: return solve<5>();
      case 6: return solve<6>();
      case 7: return solve<7>();
      case 8: return solve<8>();
    }
    return false;
  }
};

// The step's impulses taken, and v moved by them, if they are within their
// bounds (to the convergence tolerance); else nothing is.
bool take_within_bounds(Solver& solver, const double* impulse, Velocity& v) {
  for (int r = 0; r < solver.count; ++r) {
    const Row& row = solver.rows[r];
    const double lo = row.friction ? -row.mu * impulse[r + 1] : row.lo;
    const double hi = row.friction ? row.mu * impulse[r + 1] : row.hi;
    if (!(impulse[r] >= lo - kConverged && impulse[r] <= hi + kConverged)) return false;
  }
  for (int r = 0; r < solver.count; ++r) {
    Row& row = solver.rows[r];
    if (row.friction) row.hi = row.mu * std::max(impulse[r + 1], 0.0), row.lo = -row.hi;
    const double accumulated = std::clamp(impulse[r], row.lo, row.hi);
    Solver::apply(row, accumulated - row.impulse, v);
    row.impulse = accumulated;
  }
  return true;
}

}  // namespace

bool active_set_step(Solver& solver, Velocity& v) {
  const Row* const rows = solver.rows;
  const int count = solver.count;
  int free_rows[kMaxExactRows];
  double follow[kMaxRows];  // of a free normal row: +-mu if its friction row sits at a bound
  int n = 0;
  Velocity base = v;  // v with the following friction rows already at their new bound
  for (int r = 0; r < count; ++r) follow[r] = 0.0;
  for (int r = 0; r < count; ++r) {
    const Row& row = rows[r];
    if (row.impulse > row.lo && row.impulse < row.hi) {
      if (n == kMaxExactRows) return false;
      free_rows[n++] = r;
      continue;
    }
    const Row* normal = row.friction ? &rows[r + 1] : nullptr;
    if (normal == nullptr || !(normal->impulse > 0.0) || row.hi <= 0.0) continue;
    const double sign = row.impulse == row.hi ? 1.0 : -1.0;
    follow[r + 1] = sign * row.mu;
    Solver::apply(row, sign * row.mu * normal->impulse - row.impulse, base);
  }
  if (n == 0) return false;
  // A delta = b over the free rows; columns carry their following friction row.
  FreeRows free;
  for (int c = 0; c < n; ++c) {
    const int j = free_rows[c];
    const Row& col = rows[j];
    const double f = follow[j];
    const Row& t = rows[j > 0 ? j - 1 : j];
    free.j[c][0] = col.jq[0], free.j[c][1] = col.jq[1], free.j[c][2] = col.jb[0], free.j[c][3] = col.jb[1],
    free.j[c][4] = col.jb[2];
    free.w[c][0] = col.wq[0] + f * t.wq[0], free.w[c][1] = col.wq[1] + f * t.wq[1];
    free.w[c][2] = col.wb[0] + f * t.wb[0], free.w[c][3] = col.wb[1] + f * t.wb[1];
    free.w[c][4] = col.wb[2] + f * t.wb[2];
    free.rhs[c] = col.target - Solver::velocity(col, base);
    free.impulse[c] = col.impulse;
  }
  if (!free.solve(n)) return false;
  double impulse[kMaxRows];
  for (int r = 0; r < count; ++r) impulse[r] = rows[r].impulse;
  for (int c = 0; c < n; ++c) impulse[free_rows[c]] = free.impulse[c];
  for (int r = 0; r < count; ++r)
    if (follow[r] != 0.0) impulse[r - 1] = follow[r] * impulse[r];
  return take_within_bounds(solver, impulse, v);
}

}  // namespace serene::curling::soa
