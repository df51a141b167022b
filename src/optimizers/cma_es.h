// CMA-ES, the covariance matrix adaptation evolution strategy, as in N. Hansen, "The CMA Evolution
// Strategy: A Tutorial" (arXiv:1604.00772), with the tutorial's default strategy parameters.
// Minimises; the caller samples a population with sample(), evaluates it and passes the fitness
// values to update(). Internal to src/optimizers (tests include it to check the algorithm on
// benchmark functions).
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "grl/core/rng.h"
#include "grl/core/types.h"

namespace grl {

class CmaEs {
 public:
  // `mean` is the start point; `sigma` the initial standard deviation per coordinate (one value
  // = the same for all); lambda 0 = 4 + floor(3 ln n).
  CmaEs(const Vector& mean, const Vector& sigma, int lambda = 0) { init(mean, sigma, lambda); }
  CmaEs() = default;

  void init(const Vector& mean, const Vector& sigma, int lambda = 0) {
    n_ = mean.size();
    const double n = static_cast<double>(n_);
    lambda_ = lambda > 0 ? lambda : 4 + static_cast<int>(std::floor(3 * std::log(n)));
    mu_ = lambda_ / 2;
    weights_.resize(mu_);
    for (int i = 0; i < mu_; ++i) weights_[i] = std::log((lambda_ + 1) / 2.0) - std::log(i + 1.0);
    weights_ /= weights_.sum();
    mueff_ = 1 / weights_.squaredNorm();
    cc_ = (4 + mueff_ / n) / (n + 4 + 2 * mueff_ / n);
    cs_ = (mueff_ + 2) / (n + mueff_ + 5);
    c1_ = 2 / ((n + 1.3) * (n + 1.3) + mueff_);
    cmu_ = std::min(1 - c1_, 2 * (mueff_ - 2 + 1 / mueff_) / ((n + 2) * (n + 2) + mueff_));
    damps_ = 1 + 2 * std::max(0.0, std::sqrt((mueff_ - 1) / (n + 1)) - 1) + cs_;
    chin_ = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
    mean_ = mean;
    Vector s = sigma.size() == 1 ? Vector::Constant(n_, sigma[0]) : sigma;
    sigma_ = s.mean();
    if (!(sigma_ > 0)) sigma_ = 1;
    D_ = s / sigma_;  // C = diag((s / sigma)^2)
    B_ = Matrix::Identity(n_, n_);
    C_ = D_.cwiseProduct(D_).asDiagonal();
    invsqrtC_ = D_.cwiseInverse().asDiagonal();
    pc_ = Vector::Zero(n_);
    ps_ = Vector::Zero(n_);
    generation_ = 0;
    evaluations_ = 0;
    eigen_generation_ = 0;
    population_.assign(static_cast<size_t>(lambda_), Vector::Zero(n_));
  }

  // Draws a new population (lambda_ candidates).
  const std::vector<Vector>& sample(Rng& rng) {
    z_.resize(n_);
    for (Vector& x : population_) {
      for (Eigen::Index i = 0; i < n_; ++i) z_[i] = rng.normal();
      x = mean_ + sigma_ * (B_ * D_.cwiseProduct(z_));
    }
    return population_;
  }

  // Updates the distribution from the fitness (lower is better) of the current population.
  void update(const std::vector<double>& fitness) {
    const double n = static_cast<double>(n_);
    order_.resize(population_.size());
    std::iota(order_.begin(), order_.end(), 0);
    std::stable_sort(order_.begin(), order_.end(), [&](size_t a, size_t b) { return fitness[a] < fitness[b]; });
    evaluations_ += static_cast<int64_t>(population_.size());
    ++generation_;
    const Vector old = mean_;
    mean_.setZero();
    for (int i = 0; i < mu_; ++i) mean_ += weights_[i] * population_[order_[i]];
    const Vector yw = (mean_ - old) / sigma_;
    ps_ = (1 - cs_) * ps_ + std::sqrt(cs_ * (2 - cs_) * mueff_) * (invsqrtC_ * yw);
    const double psn = ps_.norm() / std::sqrt(1 - std::pow(1 - cs_, 2.0 * generation_));
    const bool hsig = psn < (1.4 + 2 / (n + 1)) * chin_;
    pc_ = (1 - cc_) * pc_ + (hsig ? std::sqrt(cc_ * (2 - cc_) * mueff_) : 0.0) * yw;
    Matrix rank_mu = Matrix::Zero(n_, n_);
    for (int i = 0; i < mu_; ++i) {
      const Vector y = (population_[order_[i]] - old) / sigma_;
      rank_mu += weights_[i] * y * y.transpose();
    }
    const double dh = hsig ? 0 : cc_ * (2 - cc_);
    C_ = (1 - c1_ - cmu_ + c1_ * dh) * C_ + c1_ * pc_ * pc_.transpose() + cmu_ * rank_mu;
    sigma_ *= std::exp((cs_ / damps_) * (ps_.norm() / chin_ - 1));
    // Eigendecomposition, at most every lambda / (c1 + cmu) / n / 10 generations (tutorial).
    if (evaluations_ - eigen_generation_ > lambda_ / (c1_ + cmu_) / n / 10) {
      eigen_generation_ = evaluations_;
      C_ = 0.5 * (C_ + C_.transpose()).eval();
      Eigen::SelfAdjointEigenSolver<Matrix> es(C_);
      B_ = es.eigenvectors();
      D_ = es.eigenvalues().cwiseMax(1e-300).cwiseSqrt();
      invsqrtC_ = B_ * D_.cwiseInverse().asDiagonal() * B_.transpose();
    }
  }

  int lambda() const { return lambda_; }
  int mu() const { return mu_; }
  double sigma() const { return sigma_; }
  const Vector& mean() const { return mean_; }
  const Matrix& covariance() const { return C_; }
  const std::vector<Vector>& population() const { return population_; }
  int64_t generation() const { return generation_; }
  int64_t evaluations() const { return evaluations_; }
  // Condition number of C.
  double condition() const { return (D_.maxCoeff() * D_.maxCoeff()) / (D_.minCoeff() * D_.minCoeff()); }

 private:
  Eigen::Index n_ = 0;
  int lambda_ = 0, mu_ = 0;
  Vector weights_, mean_, D_, pc_, ps_, z_;
  Matrix B_, C_, invsqrtC_;
  double mueff_ = 0, cc_ = 0, cs_ = 0, c1_ = 0, cmu_ = 0, damps_ = 0, chin_ = 0, sigma_ = 1;
  int64_t generation_ = 0, evaluations_ = 0, eigen_generation_ = 0;
  std::vector<Vector> population_;
  std::vector<size_t> order_;
};

}  // namespace grl
