// discretizer/peaked: like discretizer/uniform, but with more points near the center of each
// dimension. With k = peaking (1 = uniform) and the uniform grid x_m = -1 + 2m/(steps-1):
//
//   value_m = center + half_range * f(x_m),   f(x) = x (1/k + (1 - 1/k) |x|)
//
// f is odd and monotone with f(+-1) = +-1: the grid still spans [min, max], its spacing at the
// center is 1/k of the uniform spacing and at the edges (2 - 1/k) times it. Points are
// enumerated first dimension fastest, as in discretizer/uniform.
#include <cmath>

#include "grid.h"
#include "grl/core/text.h"

namespace grl {
namespace {

class PeakedDiscretizer : public GridDiscretizer {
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
    const Vector peaking = config.get<Vector>("peaking");
    const std::vector<int> steps = box_steps(min, max, config.get<Vector>("steps"));
    if (peaking.size() != 1 && peaking.size() != min.size()) {
      throw ConfigError("'peaking' should have 1 or " + std::to_string(min.size()) + " entries, found " +
                            text::format_vector(peaking),
                        path());
    }
    std::vector<std::vector<double>> values;
    for (Eigen::Index d = 0; d < min.size(); ++d) {
      const int n = steps[static_cast<size_t>(d)];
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
      values.push_back(std::move(v));
    }
    set_values(std::move(values));
  }
};

GRL_REGISTER_TYPE(PeakedDiscretizer, "discretizer/peaked", "Peaked discretizer, with more resolution around center");

}  // namespace
}  // namespace grl
