// discretizer/peaked: like discretizer/uniform, but with more points near the center of each
// dimension. With k = peaking (1 = uniform) and the uniform grid x_m = -1 + 2m/(steps-1):
//
//   value_m = center + half_range * f(x_m),   f(x) = x (1/k + (1 - 1/k) |x|)
//
// f is odd and monotone with f(+-1) = +-1: the grid still spans [min, max], its spacing at the
// center is 1/k of the uniform spacing and at the edges (2 - 1/k) times it. Points are
// enumerated first dimension fastest, as in discretizer/uniform.
#include <cmath>

#include "grl/core/text.h"
#include "grl/discretizers/discretizer.h"

namespace grl {
namespace {

class PeakedDiscretizer : public Discretizer {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    const std::string r = text::starts_with(role, "observation") ? "observation" : "action";
    config->push_back(CRP::Vec("min", "vector." + r + "_min", "Lower limit", Vector()).system());
    config->push_back(CRP::Vec("max", "vector." + r + "_max", "Upper limit", Vector()).system());
    config->push_back(CRP::Vec("steps", "Discretization steps per dimension", Vector()));
    config->push_back(CRP::Vec("peaking", "Extra resolution factor around center (offset by 1/factor at edges)",
                               Vector::Ones(1))
                          .min(1));
  }

  void configure(Configuration& config) override {
    const Vector min = config.get<Vector>("min"), max = config.get<Vector>("max");
    const Vector steps = config.get<Vector>("steps"), peaking = config.get<Vector>("peaking");
    if (min.size() == 0) throw ConfigError("'min' is empty; give the lower limits", path());
    if (max.size() != min.size()) {
      throw ConfigError("'max' has " + std::to_string(max.size()) + " elements but 'min' has " +
                            std::to_string(min.size()),
                        path());
    }
    if (steps.size() != min.size()) {
      throw ConfigError("'steps' should have one entry per dimension (" + std::to_string(min.size()) + "), found " +
                            text::format_vector(steps),
                        path());
    }
    if (peaking.size() != 1 && peaking.size() != min.size()) {
      throw ConfigError("'peaking' should have 1 or " + std::to_string(min.size()) + " entries, found " +
                            text::format_vector(peaking),
                        path());
    }
    values_.clear();
    size_t total = 1;
    for (Eigen::Index d = 0; d < min.size(); ++d) {
      if (steps[d] < 1 || steps[d] != std::floor(steps[d]))
        throw ConfigError("'steps' must be positive integers, found " + text::format_vector(steps), path());
      const int n = static_cast<int>(steps[d]);
      const double k = peaking.size() == 1 ? peaking[0] : peaking[d];
      const double center = (min[d] + max[d]) / 2, half = (max[d] - min[d]) / 2;
      std::vector<double> v(n);
      for (int m = 0; m < n; ++m) {
        const double x = n == 1 ? 0.0 : -1 + 2.0 * m / (n - 1);
        v[m] = center + half * x * (1 / k + (1 - 1 / k) * std::fabs(x));
      }
      if (n > 1) {
        v.front() = min[d];  // exactly the limits
        v.back() = max[d];
      }
      values_.push_back(v);
      total *= static_cast<size_t>(n);
      if (total > 100000000) throw ConfigError("too many discretization points", path());
    }
    points_.assign(total, Vector(min.size()));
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
  std::vector<std::vector<double>> values_;
  std::vector<Vector> points_;
};

GRL_REGISTER_TYPE(PeakedDiscretizer, "discretizer/peaked", "Peaked discretizer, with more resolution around center");

}  // namespace
}  // namespace grl
