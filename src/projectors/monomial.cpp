// projector/monomial: every monomial prod_d (x_d - o_d)^e_d of total degree sum_d e_d <= `degree`
// around the origin o = `operating_input`, as a dense vector. Features are ordered by total degree
// (the constant 1 first, then the D linear terms, ...); within a degree, exponent vectors follow
// the odometer order with the first dimension fastest (degree 2 in 2-D: x0^2, x0 x1, x1^2).
// There are C(D + degree, degree) features.
#include <cmath>

#include "grl/core/text.h"
#include "grl/projectors/projector.h"
#include "projector_util.h"

namespace grl {
namespace {

constexpr size_t kMaxFeatures = size_t(1) << 24;

class MonomialProjector : public Projector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("operating_input", "Origin", Vector()));
    config->push_back(CRP::Int("degree", "Maximum degree of monomials", 1).range(0, 64));
    config->push_back(CRP::Provided("memory", "int.memory", "Feature vector size"));
  }

  void configure(Configuration& config) override {
    origin_ = config.get<Vector>("operating_input");
    degree_ = config.get<int>("degree");
    if (origin_.size() == 0)
      throw ConfigError("'operating_input' is empty; give the origin, one value per input dimension", path());
    dims_ = static_cast<size_t>(origin_.size());
    exponents_.clear();
    std::vector<int> e(dims_);
    for (int g = 0; g <= degree_; ++g) {
      // Odometer over {0..g}^D, first dimension fastest, keeping exponent vectors of total g.
      std::fill(e.begin(), e.end(), 0);
      while (true) {
        int sum = 0;
        for (int x : e) sum += x;
        if (sum == g) {
          exponents_.insert(exponents_.end(), e.begin(), e.end());
          if (exponents_.size() / dims_ > kMaxFeatures)
            throw ConfigError("too many monomials; lower 'degree'", path());
        }
        size_t d = 0;
        while (d < dims_ && ++e[d] > g) e[d++] = 0;
        if (d == dims_) break;
      }
    }
    features_ = exponents_.size() / dims_;
    powers_.resize(dims_ * static_cast<size_t>(degree_ + 1));
    config.set("memory", static_cast<int64_t>(features_));
  }

  size_t memory() const override { return features_; }

  void project(const Vector& in, Projection* out) const override {
    projector_util::check_size(in, static_cast<Eigen::Index>(dims_), path());
    const size_t stride = static_cast<size_t>(degree_) + 1;
    for (size_t d = 0; d < dims_; ++d) {
      const double x = in[static_cast<Eigen::Index>(d)] - origin_[static_cast<Eigen::Index>(d)];
      double p = 1;
      for (size_t k = 0; k < stride; ++k, p *= x) powers_[d * stride + k] = p;
    }
    out->set_dense(static_cast<Eigen::Index>(features_));
    const int* e = exponents_.data();
    for (size_t f = 0; f < features_; ++f, e += dims_) {
      double v = 1;
      for (size_t d = 0; d < dims_; ++d) v *= powers_[d * stride + static_cast<size_t>(e[d])];
      out->dense[static_cast<Eigen::Index>(f)] = v;
    }
  }

 private:
  Vector origin_;
  int degree_ = 1;
  size_t dims_ = 0, features_ = 0;
  std::vector<int> exponents_;
  mutable std::vector<double> powers_;
};

GRL_REGISTER_TYPE(MonomialProjector, "projector/monomial", "Monomial basis function projector",
                  "projector/power");

}  // namespace
}  // namespace grl
