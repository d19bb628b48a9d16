#pragma once
// The ant's soft constraints and MuJoCo's primal problem (docs/tasks/antmaze.md,
// "The SoA backend"): joint limits and pyramidal contact rows with MuJoCo's
// impedance, reference acceleration and regularisation, then
//
//   qacc = argmin 1/2 (a - a_smooth)' M (a - a_smooth) + sum_{rows with J a < aref} 1/2 D (J a - aref)^2,
//
// a strictly convex piecewise quadratic, solved exactly by Newton's method
// with an exact line search (MuJoCo's Newton stops within its tolerance of
// the same minimum). The Gauss term is written with f = M a_smooth, so the
// solve needs no a_smooth; it starts from the last solution (MuJoCo starts
// from the better of that and a_smooth: the same minimum, other iterations).
#include <vector>

#include "tasks/antmaze/soa_ant_collide.hpp"
#include "tasks/antmaze/soa_ant_dynamics.hpp"

namespace serene::antmaze::soa {

struct ConstraintRow {
  double jacobian[kDofs];  // zero outside the row's dofs
  const DofPath* dofs;     // the dofs the row moves (AntTree's moving or alone)
  double aref, weight;     // reference acceleration, D = 1 / R
};

// The rows of one evaluation, kept allocated from one to the next.
class ConstraintRows {
 public:
  int count = 0;
  void clear() { count = 0; }
  ConstraintRow& add() {
    if (static_cast<std::size_t>(count) == storage_.size()) storage_.emplace_back();
    return storage_[count++];
  }
  const ConstraintRow& operator[](int i) const { return storage_[i]; }

 private:
  std::vector<ConstraintRow> storage_;
};

// MuJoCo's impedance d(pos - margin) of a row (getimpedance).
double impedance(const Softness& softness, double pos, double margin);

void build_rows(const SoaAntModel& model, const AntSmooth& smooth, const AntTree& tree, const double* qpos,
                const double* qvel, const std::vector<Contact>& contacts, ConstraintRows& rows);

// One ant's scratch of the solve, reused.
struct SolverScratch {
  std::vector<double> jar, direction_rows;  // J a - aref, J d
  std::vector<double> breaks;
  std::vector<int> order;
  std::vector<unsigned char> active;
};

// The minimiser above for ants[0 .. count) of a group, ant l's M and f in
// lane l of `lanes`, its rows in rows[l], starting from warm[l] (the last
// solution, or anything), into qacc[l]. The ants step their Newton
// iterations together, the factor and the solves of the Hessians lane by
// lane (each ant's numbers its own). iterations[l]: ant l's Newton
// iterations, or -1 if it met a non-finite value.
void solve_constraints(const AntTree& tree, const DynamicsLanes& lanes, int count, const ConstraintRows* rows,
                       const double* const warm[], double* const qacc[], int* iterations, SolverScratch* scratch);

}  // namespace serene::antmaze::soa
