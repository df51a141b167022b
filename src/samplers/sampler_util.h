// Shared pieces of the exploring samplers (algorithm facts B.6): the discretized action grid, an
// Ornstein-Uhlenbeck noise process and the (per-action) epsilon choice.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "grl/core/configurable.h"
#include "grl/discretizers/discretizer.h"
#include "grl/samplers/sampler.h"
#include "grl/signals/signal.h"

namespace grl::samplers {

// A parameter given per dimension; a single element applies to every dimension.
inline double at(const Vector& v, Eigen::Index i) { return v.size() == 1 ? v[0] : v[i]; }

inline void check_per_dimension(const Vector& v, const char* name, Eigen::Index dims, const std::string& path) {
  if (v.size() != 1 && v.size() != dims) {
    throw ConfigError(std::string("'") + name + "' should have 1 or " + std::to_string(dims) +
                          " elements (one per action dimension), found " + std::to_string(v.size()),
                      path);
  }
}

// The discretizer's points and their per-dimension range.
struct ActionGrid {
  Discretizer* discretizer = nullptr;
  Vector first, last;  // per dimension: smallest and largest value over the points

  void configure(Discretizer* d, const std::string& path) {
    discretizer = d;
    const std::vector<Vector>& p = points();
    if (p.empty()) throw ConfigError("the discretizer offers no actions", path);
    first = p[0];
    last = p[0];
    for (const Vector& x : p) {
      first = first.cwiseMin(x);
      last = last.cwiseMax(x);
    }
  }
  const std::vector<Vector>& points() const { return discretizer->options(Vector()); }
  Eigen::Index dims() const { return first.size(); }
  void check_values(const Vector& values, const std::string& path) const {
    if (static_cast<size_t>(values.size()) != points().size()) {
      throw ConfigError("the sampler's discretizer has " + std::to_string(points().size()) +
                            " actions but it is given " + std::to_string(values.size()) + " values",
                        path);
    }
  }
};

// n <- n + theta (center - n) + sigma N(0, 1), per dimension; reset to center. If a signal is
// attached, the state is read from it before and written to it after every step, so other
// components can observe or change it.
class OuProcess {
 public:
  void configure(const Vector& theta, const Vector& sigma, const Vector& center, Eigen::Index dims,
                 VectorSignal* signal, const std::string& path) {
    check_per_dimension(theta, "theta", dims, path);
    check_per_dimension(sigma, "sigma", dims, path);
    check_per_dimension(center, "center", dims, path);
    theta_ = theta;
    sigma_ = sigma;
    center_ = center;
    signal_ = signal;
    n_.resize(dims);
    reset();
  }
  void reset() {
    for (Eigen::Index i = 0; i < n_.size(); ++i) n_[i] = at(center_, i);
    if (signal_) signal_->set(n_);
  }
  const Vector& evolve(Rng& rng) {
    pull();
    for (Eigen::Index i = 0; i < n_.size(); ++i)
      n_[i] += at(theta_, i) * (at(center_, i) - n_[i]) + at(sigma_, i) * rng.normal();
    if (signal_) signal_->set(n_);
    return n_;
  }
  const Vector& state() {
    pull();
    return n_;
  }
  double center(Eigen::Index i) const { return at(center_, i); }
  double theta(Eigen::Index i) const { return at(theta_, i); }
  double sigma(Eigen::Index i) const { return at(sigma_, i); }

 private:
  void pull() {
    if (!signal_) return;
    signal_->get(&pulled_);
    if (pulled_.size() == n_.size()) n_ = pulled_;
  }
  Vector theta_, sigma_, center_, n_, pulled_;
  VectorSignal* signal_ = nullptr;
};

// Half-width of the action range around the OU center, per dimension:
// max(last - center, center - first).
inline void ou_scale(const ActionGrid& grid, const OuProcess& ou, Vector* scale) {
  scale->resize(grid.dims());
  for (Eigen::Index i = 0; i < grid.dims(); ++i)
    (*scale)[i] = std::max(grid.last[i] - ou.center(i), ou.center(i) - grid.first[i]);
}

// Greedy over the indices with mask[k] (all if mask is empty); random ties if `random_ties`.
inline size_t masked_greedy(const Vector& values, const std::vector<char>& mask, bool random_ties, Rng& rng) {
  if (mask.empty()) return greedy_index(values, random_ties, rng);
  double best = -kInf;
  size_t arg = 0, ties = 0;
  bool any = false;
  for (Eigen::Index k = 0; k < values.size(); ++k) {
    if (!mask[static_cast<size_t>(k)]) continue;
    if (!any || values[k] > best) {
      best = values[k];
      arg = static_cast<size_t>(k);
      ties = 1;
      any = true;
    } else if (values[k] == best) {
      ++ties;
    }
  }
  if (!random_ties || ties <= 1) return arg;
  size_t pick = static_cast<size_t>(rng.integer(ties));
  for (Eigen::Index k = 0; k < values.size(); ++k)
    if (mask[static_cast<size_t>(k)] && values[k] == best && pick-- == 0) return static_cast<size_t>(k);
  return arg;
}

// The greedy distribution over the masked indices.
inline void masked_greedy_distribution(const Vector& values, const std::vector<char>& mask, bool random_ties,
                                       Vector* dist) {
  dist->setZero(values.size());
  double best = -kInf;
  Eigen::Index first = -1;
  for (Eigen::Index k = 0; k < values.size(); ++k) {
    if (!mask.empty() && !mask[static_cast<size_t>(k)]) continue;
    if (first < 0 || values[k] > best) {
      best = values[k];
      first = k;
    }
  }
  if (first < 0) return;
  if (!random_ties) {
    (*dist)[first] = 1;
    return;
  }
  double ties = 0;
  for (Eigen::Index k = 0; k < values.size(); ++k)
    if ((mask.empty() || mask[static_cast<size_t>(k)]) && values[k] == best) ties += 1;
  for (Eigen::Index k = 0; k < values.size(); ++k)
    if ((mask.empty() || mask[static_cast<size_t>(k)]) && values[k] == best) (*dist)[k] = 1 / ties;
}

// Epsilon exploration among the masked actions: with r ~ U(0,1), the eligible actions are those
// with r < epsilon_a (a single epsilon applies to all). Returns the explored index, or -1 when no
// action is eligible (then the caller acts greedily).
inline int64_t epsilon_explore(const Vector& epsilon, Eigen::Index n, const std::vector<char>& mask, Rng& rng,
                               const std::string& path) {
  if (epsilon.size() != 1 && epsilon.size() != n) {
    throw ConfigError("'epsilon' has " + std::to_string(epsilon.size()) + " entries but there are " +
                          std::to_string(n) + " actions",
                      path);
  }
  const double r = rng.uniform();
  uint64_t eligible = 0;
  for (Eigen::Index a = 0; a < n; ++a)
    eligible += (mask.empty() || mask[static_cast<size_t>(a)]) && r < at(epsilon, a);
  if (eligible == 0) return -1;
  uint64_t pick = rng.integer(eligible);
  for (Eigen::Index a = 0; a < n; ++a)
    if ((mask.empty() || mask[static_cast<size_t>(a)]) && r < at(epsilon, a) && pick-- == 0) return a;
  return -1;
}

// The distribution of epsilon_explore-then-greedy: integrates over r the uniform choice among the
// eligible actions of `explore_mask`; the remaining mass goes to the greedy distribution over
// `greedy_mask` (empty masks: all actions).
inline void epsilon_distribution(const Vector& values, const Vector& epsilon, const std::vector<char>& explore_mask,
                                 const std::vector<char>& greedy_mask, bool random_ties, Vector* dist) {
  const Eigen::Index n = values.size();
  masked_greedy_distribution(values, greedy_mask, random_ties, dist);
  std::vector<std::pair<double, Eigen::Index>> t;
  for (Eigen::Index a = 0; a < n; ++a)
    if (explore_mask.empty() || explore_mask[static_cast<size_t>(a)]) t.emplace_back(std::min(1.0, at(epsilon, a)), a);
  std::sort(t.begin(), t.end());
  Vector explore = Vector::Zero(n);
  double lower = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double upper = t[k].first;
    if (upper > lower) {
      const double share = (upper - lower) / static_cast<double>(t.size() - k);
      for (size_t j = k; j < t.size(); ++j) explore[t[j].second] += share;
    }
    lower = std::max(lower, upper);
  }
  *dist = (1 - lower) * *dist + explore;
}

}  // namespace grl::samplers
