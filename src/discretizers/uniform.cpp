// discretizer/uniform (algorithm facts B.6): `steps` evenly spaced values per dimension over
// [min, max]; the first dimension varies fastest.
#include <cmath>

#include "grl/core/text.h"
#include "grl/discretizers/discretizer.h"

namespace grl {
namespace {

class UniformDiscretizer : public Discretizer {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    // Discretizers usually span the actions; requested with role "observation" they span states.
    const std::string r = text::starts_with(role, "observation") ? "observation" : "action";
    config->push_back(CRP::Vec("min", "vector." + r + "_min", "Lower limit", Vector()).system());
    config->push_back(CRP::Vec("max", "vector." + r + "_max", "Upper limit", Vector()).system());
    config->push_back(CRP::Vec("steps", "Discretization steps per dimension", Vector()));
  }

  void configure(Configuration& config) override {
    min_ = config.get<Vector>("min");
    max_ = config.get<Vector>("max");
    const Vector steps = config.get<Vector>("steps");
    if (min_.size() == 0) throw ConfigError("'min' is empty; give the lower limits", path());
    if (max_.size() != min_.size()) {
      throw ConfigError("'max' has " + std::to_string(max_.size()) + " elements but 'min' has " +
                            std::to_string(min_.size()),
                        path());
    }
    if (steps.size() != min_.size()) {
      throw ConfigError("'steps' should have one entry per dimension (" +
                            std::to_string(min_.size()) + "), found " + text::format_vector(steps),
                        path());
    }
    size_t total = 1;
    values_.clear();
    for (Eigen::Index d = 0; d < min_.size(); ++d) {
      if (steps[d] < 1 || steps[d] != std::floor(steps[d]))
        throw ConfigError("'steps' must be positive integers, found " + text::format_vector(steps), path());
      const int n = static_cast<int>(steps[d]);
      std::vector<double> v(n);
      for (int m = 0; m < n; ++m) v[m] = n == 1 ? min_[d] : min_[d] + m * (max_[d] - min_[d]) / (n - 1);
      values_.push_back(v);
      total *= static_cast<size_t>(n);
      if (total > 100000000) throw ConfigError("too many discretization points", path());
    }
    points_.assign(total, Vector(min_.size()));
    for (size_t k = 0; k < total; ++k) {
      size_t rest = k;
      for (size_t d = 0; d < values_.size(); ++d) {
        points_[k][static_cast<Eigen::Index>(d)] = values_[d][rest % values_[d].size()];
        rest /= values_[d].size();
      }
    }
  }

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

 private:
  Vector min_, max_;
  std::vector<std::vector<double>> values_;
  std::vector<Vector> points_;
};

GRL_REGISTER_TYPE(UniformDiscretizer, "discretizer/uniform", "Uniform discretizer");

}  // namespace
}  // namespace grl
