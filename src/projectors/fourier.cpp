// projector/fourier (algorithm facts B.11): the Fourier basis of Konidaris et al. (2011).
//
// The input is scaled to s in [0, 1]^D by input_min/input_max; feature k is cos(pi c_k . s)
// ("even" parity) or sin(pi c_k . s) ("odd"), where the integer coefficient vectors c_k run over
// {0..order}^D odometer-style with the first dimension fastest, so there are (order+1)^D features.
// Feature 0 (c = 0) is the constant 1 for both parities. The output is dense.
//
// Difference from the reference: its coefficient digits wrap at D (the number of inputs) instead
// of at `order`, so it only produces the intended basis when order = D. This implementation builds
// the intended basis for every order.
//
// Cost: cos(pi c.s) = Re prod_d exp(i pi c_d s_d), so a projection takes D(order+1) sin/cos calls
// and one complex multiplication per feature, instead of one cos per feature. With several
// variants (the actions of a Q policy) the product over the shared input dimensions is computed
// once.
#include <climits>
#include <cmath>

#include "grl/core/text.h"
#include "grl/projectors/projector.h"
#include "projector_util.h"

namespace grl {
namespace {

constexpr size_t kMaxFeatures = size_t(1) << 26;

class FourierProjector : public Projector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("input_min", projector_util::limit_type(role, "min"),
                               "Lower input dimension limit (for scaling)", Vector()).system());
    config->push_back(CRP::Vec("input_max", projector_util::limit_type(role, "max"),
                               "Upper input dimension limit (for scaling)", Vector()).system());
    config->push_back(CRP::Int("order", "Order of approximation (bases per dimension)", 1).range(0, 1000));
    config->push_back(CRP::Str("parity", "Whether to use odd or even bases", "even").options({"even", "odd"}));
    config->push_back(CRP::Provided("memory", "int.memory", "Feature vector size"));
  }

  void configure(Configuration& config) override {
    projector_util::read_limits(config, path(), &min_, &max_);
    order_ = config.get<int>("order");
    odd_ = config.get<std::string>("parity") == "odd";
    dims_ = static_cast<size_t>(min_.size());
    bases_ = static_cast<size_t>(order_) + 1;
    features_ = 1;
    for (size_t d = 0; d < dims_; ++d) {
      features_ *= bases_;
      if (features_ > kMaxFeatures) {
        throw ConfigError("order " + std::to_string(order_) + " over " + std::to_string(dims_) +
                              " dimensions gives more than " + std::to_string(kMaxFeatures) +
                              " features; lower 'order'",
                          path());
      }
    }
    scale_ = (max_ - min_).cwiseInverse();
    table_re_.resize(dims_ * bases_);
    table_im_.resize(dims_ * bases_);
    re_.resize(features_);
    im_.resize(features_);
    prefix_re_.resize(features_);
    prefix_im_.resize(features_);
    config.set("memory", static_cast<int64_t>(features_));
  }

  size_t memory() const override { return features_; }

  void project(const Vector& in, Projection* out) const override {
    projector_util::check_size(in, static_cast<Eigen::Index>(dims_), path());
    tables(in, 0, dims_);
    re_[0] = 1;
    im_[0] = 0;
    const size_t n = expand(re_.data(), im_.data(), 1, 0, dims_);
    emit(n, out);
  }

  void project(const Vector& in, const std::vector<Vector>& variants,
               std::vector<Projection>* out) const override {
    projector_util::reserve(out, variants.size());
    const size_t shared = static_cast<size_t>(in.size());
    if (shared > dims_ || variants.empty()) {
      Projector::project(in, variants, out);  // lets the single-input path report the error
      return;
    }
    tables(in, 0, shared);
    prefix_re_[0] = 1;
    prefix_im_[0] = 0;
    const size_t base = expand(prefix_re_.data(), prefix_im_.data(), 1, 0, shared);
    for (size_t k = 0; k < variants.size(); ++k) {
      const Vector& v = variants[k];
      if (shared + static_cast<size_t>(v.size()) != dims_) {
        projector_util::check_size(projector_util::join(in, v, &joined_), static_cast<Eigen::Index>(dims_), path());
      }
      tables(v, shared, dims_);
      std::copy(prefix_re_.begin(), prefix_re_.begin() + static_cast<std::ptrdiff_t>(base), re_.begin());
      std::copy(prefix_im_.begin(), prefix_im_.begin() + static_cast<std::ptrdiff_t>(base), im_.begin());
      const size_t n = expand(re_.data(), im_.data(), base, shared, dims_);
      emit(n, &(*out)[k]);
    }
  }

 private:
  // exp(i pi c s_d) for c = 0..order, for dimensions [from, to); x holds dimensions from.. .
  void tables(const Vector& x, size_t from, size_t to) const {
    for (size_t d = from; d < to; ++d) {
      const Eigen::Index i = static_cast<Eigen::Index>(d);
      const double s = (x[i - static_cast<Eigen::Index>(from)] - min_[i]) * scale_[i];
      for (size_t c = 0; c < bases_; ++c) {
        const double a = M_PI * static_cast<double>(c) * s;
        table_re_[d * bases_ + c] = std::cos(a);
        table_im_[d * bases_ + c] = std::sin(a);
      }
    }
  }

  // Multiplies the `size` products in (re, im) by the tables of dimensions [from, to), first
  // dimension fastest. Returns the new size.
  size_t expand(double* re, double* im, size_t size, size_t from, size_t to) const {
    for (size_t d = from; d < to; ++d) {
      const double* tr = &table_re_[d * bases_];
      const double* ti = &table_im_[d * bases_];
      // Blocks c = order..1 are written from block 0, which is left for last (c = 0 is 1).
      for (size_t c = bases_ - 1; c >= 1; --c) {
        double* br = re + c * size;
        double* bi = im + c * size;
        const double cr = tr[c], ci = ti[c];
        for (size_t j = 0; j < size; ++j) {
          const double r = re[j], m = im[j];
          br[j] = r * cr - m * ci;
          bi[j] = r * ci + m * cr;
        }
      }
      size *= bases_;
    }
    return size;
  }

  void emit(size_t n, Projection* out) const {
    out->set_dense(static_cast<Eigen::Index>(n));
    const std::vector<double>& src = odd_ ? im_ : re_;
    for (size_t k = 0; k < n; ++k) out->dense[static_cast<Eigen::Index>(k)] = src[k];
    out->dense[0] = 1.0;  // the constant feature, for both parities
  }

  Vector min_, max_, scale_;
  int order_ = 1;
  bool odd_ = false;
  size_t dims_ = 0, bases_ = 2, features_ = 1;
  mutable std::vector<double> table_re_, table_im_, re_, im_, prefix_re_, prefix_im_;
  mutable Vector joined_;
};

GRL_REGISTER_TYPE(FourierProjector, "projector/fourier", "Fourier basis function projector");

}  // namespace
}  // namespace grl
