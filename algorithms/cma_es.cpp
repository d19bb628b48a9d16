#include "algorithms/cma_es.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace serene {

namespace {

constexpr double kTolX = 1e-12;           // relative to sigma0
constexpr double kTolXUp = 1e4;           // relative to sigma0
constexpr double kTolFun = 1e-12;
constexpr double kMaxCondition = 1e14;

template <class Values>
double range_of(const Values& values) {
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  return *high - *low;
}

}  // namespace

std::string to_string(CmaStop stop) {
  switch (stop) {
    case CmaStop::none: return "none";
    case CmaStop::tol_x: return "tol_x";
    case CmaStop::tol_x_up: return "tol_x_up";
    case CmaStop::tol_fun: return "tol_fun";
    case CmaStop::flat_fitness: return "flat_fitness";
    case CmaStop::condition_cov: return "condition_cov";
    case CmaStop::no_effect_axis: return "no_effect_axis";
    case CmaStop::no_effect_coord: return "no_effect_coord";
  }
  return "unknown";
}

int CmaEs::default_lambda(std::size_t dimension) {
  return 4 + static_cast<int>(std::floor(3 * std::log(static_cast<double>(dimension))));
}

CmaEs::CmaEs(const double* mean, std::size_t dimension, double sigma0, int lambda, double bound,
             CmaFitnessStops fitness_stops)
    : lambda_(lambda), sigma0_(sigma0), sigma_(sigma0), bound_(bound), fitness_stops_(fitness_stops) {
  if (dimension < 1) throw std::invalid_argument("CMA-ES needs a dimension of at least 1");
  if (lambda < 2) throw std::invalid_argument("CMA-ES needs a population of at least 2");
  if (!(sigma0 > 0) || !std::isfinite(sigma0)) throw std::invalid_argument("CMA-ES needs a positive, finite sigma0");
  if (!(bound > 0)) throw std::invalid_argument("CMA-ES needs a positive bound");
  const double n = static_cast<double>(dimension);
  const int mu = lambda / 2;
  weights_.resize(mu);
  for (int i = 0; i < mu; ++i) weights_[i] = std::log((lambda + 1) / 2.0) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mu_eff_ = 1.0 / weights_.squaredNorm();
  c_sigma_ = (mu_eff_ + 2) / (n + mu_eff_ + 5);
  d_sigma_ = 1 + 2 * std::max(0.0, std::sqrt((mu_eff_ - 1) / (n + 1)) - 1) + c_sigma_;
  c_c_ = (4 + mu_eff_ / n) / (n + 4 + 2 * mu_eff_ / n);
  c_1_ = 2 / ((n + 1.3) * (n + 1.3) + mu_eff_);
  c_mu_ = std::min(1 - c_1_, 2 * (mu_eff_ - 2 + 1 / mu_eff_) / ((n + 2) * (n + 2) + mu_eff_));
  chi_n_ = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
  history_length_ = 10 + static_cast<std::size_t>(std::ceil(30 * n / lambda));

  mean_ = Eigen::Map<const Eigen::VectorXd>(mean, static_cast<Eigen::Index>(dimension));
  if (!mean_.allFinite()) throw std::invalid_argument("CMA-ES needs a finite initial mean");
  path_sigma_ = Eigen::VectorXd::Zero(mean_.size());
  path_c_ = Eigen::VectorXd::Zero(mean_.size());
  covariance_ = Eigen::MatrixXd::Identity(mean_.size(), mean_.size());
  axes_ = Eigen::MatrixXd::Identity(mean_.size(), mean_.size());
  scales_ = Eigen::VectorXd::Ones(mean_.size());
  samples_.resize(mean_.size(), lambda);
}

void CmaEs::ask(Random& random, double* samples) {
  const Eigen::Index n = mean_.size();
  Eigen::VectorXd z(n);
  for (int k = 0; k < lambda_; ++k) {
    for (Eigen::Index g = 0; g < n; ++g) z[g] = random.normal();
    samples_.col(k) = (mean_ + sigma_ * (axes_ * scales_.cwiseProduct(z))).cwiseMax(-bound_).cwiseMin(bound_);
    Eigen::Map<Eigen::VectorXd>(samples + k * n, n) = samples_.col(k);
  }
  asked_ = true;
}

void CmaEs::tell(const std::vector<std::size_t>& ranking, const std::vector<double>& values) {
  if (!asked_) throw std::logic_error("CMA-ES: tell() needs a generation drawn by ask()");
  if (ranking.size() < static_cast<std::size_t>(mu()) || values.size() != static_cast<std::size_t>(lambda_))
    throw std::invalid_argument("CMA-ES: tell() needs at least mu ranked samples and lambda values");
  for (std::size_t r : ranking)
    if (r >= static_cast<std::size_t>(lambda_)) throw std::invalid_argument("CMA-ES: ranking names a sample out of range");
  asked_ = false;
  ++generation_;
  evaluations_ += lambda_;
  const Eigen::Index n = mean_.size();
  const int mu = this->mu();

  // Steps of the selected samples from the old mean, in units of sigma.
  Eigen::MatrixXd steps(n, mu);
  for (int i = 0; i < mu; ++i) steps.col(i) = (samples_.col(ranking[i]) - mean_) / sigma_;
  const Eigen::VectorXd mean_step = steps * weights_;
  mean_ += sigma_ * mean_step;

  // Cumulation: C^(-1/2) = B D^-1 B^T whitens the step for the sigma path.
  const Eigen::VectorXd whitened = axes_ * (axes_.transpose() * mean_step).cwiseQuotient(scales_);
  path_sigma_ = (1 - c_sigma_) * path_sigma_ + std::sqrt(c_sigma_ * (2 - c_sigma_) * mu_eff_) * whitened;
  const double path_sigma_norm = path_sigma_.norm();
  // h_sigma stalls the rank-one path while sigma is too small for the step.
  const bool h_sigma = path_sigma_norm / std::sqrt(1 - std::pow(1 - c_sigma_, 2.0 * generation_)) <
                       (1.4 + 2 / (static_cast<double>(n) + 1)) * chi_n_;
  path_c_ = (1 - c_c_) * path_c_;
  if (h_sigma) path_c_ += std::sqrt(c_c_ * (2 - c_c_) * mu_eff_) * mean_step;

  const double lost_variance = h_sigma ? 0.0 : c_1_ * c_c_ * (2 - c_c_);
  covariance_ *= 1 - c_1_ - c_mu_ + lost_variance;
  covariance_.noalias() += c_1_ * path_c_ * path_c_.transpose();
  covariance_.noalias() += c_mu_ * steps * weights_.asDiagonal() * steps.transpose();
  sigma_ *= std::exp(c_sigma_ / d_sigma_ * (path_sigma_norm / chi_n_ - 1));

  // B and D lag behind C by at most a fixed fraction of its learning time.
  if (static_cast<double>(evaluations_ - decomposed_at_) > lambda_ / ((c_1_ + c_mu_) * n * 10)) decompose();

  best_history_.push_back(values[ranking[0]]);
  if (best_history_.size() > history_length_) best_history_.pop_front();
  stop_ = check_stop(ranking, values);
}

void CmaEs::decompose() {
  decomposed_at_ = evaluations_;
  // Keep C exactly symmetric against rounding.
  covariance_ = Eigen::MatrixXd(covariance_.selfadjointView<Eigen::Upper>());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance_);
  if (solver.info() != Eigen::Success || !(solver.eigenvalues().minCoeff() > 0)) {
    scales_.setZero();  // condition() is then infinite: the condition_cov stop
    return;
  }
  axes_ = solver.eigenvectors();
  scales_ = solver.eigenvalues().cwiseSqrt();
}

double CmaEs::condition() const {
  const double ratio = scales_.maxCoeff() / scales_.minCoeff();
  return ratio * ratio;
}

CmaStop CmaEs::check_stop(const std::vector<std::size_t>& ranking, const std::vector<double>& values) const {
  if (!(condition() <= kMaxCondition)) return CmaStop::condition_cov;
  const Eigen::VectorXd deviations = covariance_.diagonal().cwiseSqrt();
  if ((sigma_ * path_c_.cwiseAbs()).maxCoeff() < kTolX * sigma0_ && sigma_ * deviations.maxCoeff() < kTolX * sigma0_)
    return CmaStop::tol_x;
  if (sigma_ * scales_.maxCoeff() > kTolXUp * sigma0_) return CmaStop::tol_x_up;
  if (fitness_stops_.tol_fun && best_history_.size() == history_length_ && range_of(best_history_) < kTolFun &&
      range_of(values) < kTolFun)
    return CmaStop::tol_fun;
  if (fitness_stops_.flat_fitness) {
    std::vector<double> selected(mu());
    for (int i = 0; i < mu(); ++i) selected[i] = values[ranking[i]];
    if (range_of(selected) < kTolFun) return CmaStop::flat_fitness;
  }
  const Eigen::Index axis = generation_ % mean_.size();
  if (mean_ == mean_ + 0.1 * sigma_ * scales_[axis] * axes_.col(axis)) return CmaStop::no_effect_axis;
  if (((mean_ + 0.2 * sigma_ * deviations).array() == mean_.array()).any()) return CmaStop::no_effect_coord;
  return CmaStop::none;
}

}  // namespace serene
