// The grid shared by discretizer/uniform and discretizer/peaked: a list of values per dimension,
// their product enumerated first dimension fastest, and the nearest grid point of a vector.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "grl/core/errors.h"
#include "grl/core/text.h"
#include "grl/discretizers/discretizer.h"

namespace grl {

class GridDiscretizer : public Discretizer {
 public:
  const std::vector<Vector>& options(const Vector& point) override { return points_; }
  size_t size() const override { return points_.size(); }

  size_t discretize(const Vector& v) const override {
    size_t index = 0, stride = 1;
    for (size_t d = 0; d < values_.size(); ++d) {
      const double x = v[static_cast<Eigen::Index>(d)];
      size_t best = 0;
      double best_distance = std::fabs(values_[d][0] - x);
      for (size_t m = 1; m < values_[d].size(); ++m) {
        const double dist = std::fabs(values_[d][m] - x);
        if (dist < best_distance) {
          best_distance = dist;
          best = m;
        }
      }
      index += best * stride;
      stride *= values_[d].size();
    }
    return index;
  }

 protected:
  static constexpr size_t kMaxPoints = 100000000;

  // Checks that `min`, `max` and `steps` describe a box (same non-zero size, positive integer
  // steps) and returns the steps as integers.
  std::vector<int> box_steps(const Vector& min, const Vector& max, const Vector& steps) const {
    if (min.size() == 0) throw ConfigError("'min' is empty; give the lower limits", path());
    if (max.size() != min.size()) {
      throw ConfigError("'max' has " + std::to_string(max.size()) + " elements but 'min' has " +
                            std::to_string(min.size()),
                        path());
    }
    if (steps.size() != min.size()) {
      throw ConfigError("'steps' should have one entry per dimension (" +
                            std::to_string(min.size()) + "), found " + text::format_vector(steps),
                        path());
    }
    std::vector<int> n(static_cast<size_t>(steps.size()));
    double total = 1;
    for (Eigen::Index d = 0; d < steps.size(); ++d) {
      if (!(steps[d] >= 1) || steps[d] != std::floor(steps[d]))
        throw ConfigError("'steps' must be positive integers, found " + text::format_vector(steps),
                          path());
      total *= steps[d];
      if (total > kMaxPoints)
        throw ConfigError("too many discretization points: 'steps' " + text::format_vector(steps) +
                              " gives more than " + std::to_string(kMaxPoints),
                          path());
      n[static_cast<size_t>(d)] = static_cast<int>(steps[d]);
    }
    return n;
  }

  // Sets the values of every dimension and enumerates their product.
  void set_values(std::vector<std::vector<double>> values) {
    size_t total = 1;
    for (const auto& v : values) total *= v.size();
    values_ = std::move(values);
    points_.assign(total, Vector(static_cast<Eigen::Index>(values_.size())));
    for (size_t k = 0; k < total; ++k) {
      size_t rest = k;
      for (size_t d = 0; d < values_.size(); ++d) {
        points_[k][static_cast<Eigen::Index>(d)] = values_[d][rest % values_[d].size()];
        rest /= values_[d].size();
      }
    }
  }

 private:
  std::vector<std::vector<double>> values_;
  std::vector<Vector> points_;
};

}  // namespace grl
