#pragma once
// CMA-ES, (mu/mu_w, lambda) with rank-one and rank-mu covariance updates and
// cumulative step-size adaptation, as in Hansen's tutorial ("The CMA
// Evolution Strategy: A Tutorial", 2016; positive weights only, no active
// update). The caller evaluates and ranks: ask() draws a generation, tell()
// takes its ranking, best first. Normals come from the project's Random, so
// one seed fixes a run; Eigen runs single-threaded.
#include <Eigen/Dense>
#include <cstddef>
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include "engine/random.hpp"

namespace serene {

// CMA-ES's own stop conditions (the tutorial, appendix B.3), plus flat
// fitness, the stop of Hansen's reference codes that CMA-ME's optimizing
// emitter restarts on (docs/spec.md §4).
enum class CmaStop {
  none,
  tol_x,            // every sigma * p_c_i and sigma * sqrt(C_ii) below 1e-12 sigma0
  tol_x_up,         // sigma * max(D) grew beyond 1e4 sigma0: sigma0 was far too small
  tol_fun,          // best values of the last 10 + ceil(30 n / lambda) generations, and all
                    // values of the last one, within a range below 1e-12
  flat_fitness,     // the values of the mu best-ranked samples within a range below 1e-12
  condition_cov,    // condition number of C above 1e14
  no_effect_axis,   // adding 0.1 sigma along a principal axis leaves the mean unchanged
  no_effect_coord,  // adding 0.2 sigma sqrt(C_ii) to a coordinate leaves it unchanged
};
std::string to_string(CmaStop stop);

// The stops that read the objective values; the others guard the numerics
// and always apply.
struct CmaFitnessStops {
  bool tol_fun = true;
  bool flat_fitness = false;
};

class CmaEs {
 public:
  // Starts at `mean` (n values) with step size sigma0 and C = I. Samples are
  // clipped to [-bound, bound] and CMA-ES learns from the clipped points,
  // the ones the caller evaluates.
  CmaEs(const double* mean, std::size_t dimension, double sigma0, int lambda,
        double bound = std::numeric_limits<double>::infinity(), CmaFitnessStops fitness_stops = {});

  // The tutorial's default population, 4 + floor(3 ln n).
  static int default_lambda(std::size_t dimension);

  std::size_t dimension() const { return static_cast<std::size_t>(mean_.size()); }
  int lambda() const { return lambda_; }
  int mu() const { return static_cast<int>(weights_.size()); }

  // Draws a generation: lambda rows of n genes, row-major, into `samples`.
  void ask(Random& random, double* samples);
  // Updates from the last generation drawn. `ranking` lists at least mu of
  // its sample indices, best first; `values` holds every sample's objective
  // (in sample order), read only by the tol_fun and flat_fitness stops.
  void tell(const std::vector<std::size_t>& ranking, const std::vector<double>& values);

  CmaStop stop() const { return stop_; }
  const Eigen::VectorXd& mean() const { return mean_; }
  double sigma() const { return sigma_; }
  long generations() const { return generation_; }
  // Square of the ratio of the largest to the smallest axis of C.
  double condition() const;

 private:
  void decompose();
  CmaStop check_stop(const std::vector<std::size_t>& ranking, const std::vector<double>& values) const;

  int lambda_;
  double sigma0_, sigma_, bound_;
  CmaFitnessStops fitness_stops_;
  Eigen::VectorXd weights_;  // mu recombination weights, summing to 1
  double mu_eff_, c_sigma_, d_sigma_, c_c_, c_1_, c_mu_, chi_n_;
  Eigen::VectorXd mean_, path_sigma_, path_c_;
  Eigen::MatrixXd covariance_;
  Eigen::MatrixXd axes_;    // B: eigenvectors of C, one a column
  Eigen::VectorXd scales_;  // D: square roots of C's eigenvalues
  Eigen::MatrixXd samples_; // the last generation, one sample a column
  bool asked_ = false;
  long generation_ = 0;
  long evaluations_ = 0;
  long decomposed_at_ = 0;  // evaluations when B and D were last computed
  std::deque<double> best_history_;
  std::size_t history_length_;
  CmaStop stop_ = CmaStop::none;
};

}  // namespace serene
