// discretizer/uniform (algorithm facts B.6): `steps` evenly spaced values per dimension over
// [min, max]; the first dimension varies fastest.
#include "grid.h"
#include "grl/core/text.h"

namespace grl {
namespace {

class UniformDiscretizer : public GridDiscretizer {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    // Discretizers usually span the actions; requested with role "observation" they span states.
    const std::string r = text::starts_with(role, "observation") ? "observation" : "action";
    config->push_back(CRP::Vec("min", "vector." + r + "_min", "Lower limit", Vector()).system());
    config->push_back(CRP::Vec("max", "vector." + r + "_max", "Upper limit", Vector()).system());
    config->push_back(CRP::Vec("steps", "Discretization steps per dimension", Vector()));
  }

  void configure(Configuration& config) override {
    const Vector min = config.get<Vector>("min"), max = config.get<Vector>("max");
    const std::vector<int> steps = box_steps(min, max, config.get<Vector>("steps"));
    std::vector<std::vector<double>> values;
    for (Eigen::Index d = 0; d < min.size(); ++d) {
      const int n = steps[static_cast<size_t>(d)];
      std::vector<double> v(n);
      for (int m = 0; m < n; ++m) v[m] = n == 1 ? min[d] : min[d] + m * (max[d] - min[d]) / (n - 1);
      values.push_back(std::move(v));
    }
    set_values(std::move(values));
  }
};

GRL_REGISTER_TYPE(UniformDiscretizer, "discretizer/uniform", "Uniform discretizer");

}  // namespace
}  // namespace grl
