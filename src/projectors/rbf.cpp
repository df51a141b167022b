// Radial basis functions on a grid of `steps` centers per dimension over [input_min, input_max]
// (algorithm facts B.11); center spacing (max - min) / (steps - 1); center indices are
// sum_d idx_d * stride_d with the first dimension fastest. Both give weighted index projections,
// which a linear representation updates with normalized LMS.
//
// * projector/rbf (also projector/rbf/triangle): triangular (multilinear) basis functions. The
//   input is clamped to the grid; the 2^D corners of the cell containing it are active with
//   weights prod_d (1 - f_d or f_d), where f_d is the position within the cell. The weights sum to
//   1 and the read interpolates the corner parameters multilinearly.
// * projector/rbf/gauss (also projector/rbf/gaussian): Gaussian basis functions of width `sigma`
//   (in grid spacings): every center at squared grid distance d^2 < -sigma^2 ln(cutoff) is active
//   with weight exp(-d^2 / sigma^2). Only the centers in the bounding box of that radius are
//   visited.
#include <climits>
#include <cmath>

#include "grl/core/text.h"
#include "grl/projectors/projector.h"
#include "projector_util.h"

namespace grl {
namespace {

constexpr size_t kMaxCenters = size_t(1) << 40;

class GridRbfProjector : public Projector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("input_min", projector_util::limit_type(role, "min"), "Lower input dimension limit",
                               Vector()).system());
    config->push_back(CRP::Vec("input_max", projector_util::limit_type(role, "max"), "Upper input dimension limit",
                               Vector()).system());
    config->push_back(CRP::Vec("steps", "Basis functions per dimension", Vector()));
    config->push_back(CRP::Provided("memory", "int.memory", "RBF size"));
  }

  void configure(Configuration& config) override {
    projector_util::read_limits(config, path(), &min_, &max_);
    const Vector steps = config.get<Vector>("steps");
    dims_ = static_cast<size_t>(min_.size());
    if (static_cast<size_t>(steps.size()) != dims_) {
      throw ConfigError("'steps' should have one entry per input dimension (" + std::to_string(dims_) +
                            "), found " + text::format_vector(steps),
                        path());
    }
    steps_.resize(dims_);
    stride_.resize(dims_);
    size_ = 1;
    for (size_t d = 0; d < dims_; ++d) {
      const double s = steps[static_cast<Eigen::Index>(d)];
      if (!(s >= 2) || s != std::floor(s) || s > 1e9)
        throw ConfigError("'steps' must be integers of at least 2, found " + text::format_vector(steps), path());
      steps_[d] = static_cast<int64_t>(s);
      stride_[d] = static_cast<int64_t>(size_);
      size_ *= static_cast<size_t>(s);
      if (size_ > kMaxCenters) throw ConfigError("too many basis functions; lower 'steps'", path());
    }
    scale_.resize(min_.size());
    for (size_t d = 0; d < dims_; ++d) {
      const Eigen::Index i = static_cast<Eigen::Index>(d);
      scale_[i] = static_cast<double>(steps_[d] - 1) / (max_[i] - min_[i]);
    }
    grid_.resize(dims_);
    config.set("memory", static_cast<int64_t>(size_));
  }

  size_t memory() const override { return size_; }

 protected:
  // Input position in grid units (0 .. steps-1 inside the box).
  void locate(const Vector& in) const {
    projector_util::check_size(in, static_cast<Eigen::Index>(dims_), path());
    for (size_t d = 0; d < dims_; ++d) {
      const Eigen::Index i = static_cast<Eigen::Index>(d);
      grid_[d] = (in[i] - min_[i]) * scale_[i];
    }
  }

  Vector min_, max_, scale_;
  size_t dims_ = 0, size_ = 1;
  std::vector<int64_t> steps_, stride_;
  mutable std::vector<double> grid_;
};

class TriangleRbfProjector : public GridRbfProjector {
 public:
  void configure(Configuration& config) override {
    GridRbfProjector::configure(config);
    if (dims_ > 20) throw ConfigError("triangular RBFs over more than 20 dimensions (2^D corners) are not supported", path());
    cell_.resize(dims_);
    frac_.resize(dims_);
  }

  void project(const Vector& in, Projection* out) const override {
    locate(in);
    int64_t base = 0;
    for (size_t d = 0; d < dims_; ++d) {
      double u = grid_[d];
      const double top = static_cast<double>(steps_[d] - 1);
      if (!(u > 0)) u = 0;  // clamps NaN too
      if (u > top) u = top;
      int64_t c = static_cast<int64_t>(std::floor(u));
      if (c > steps_[d] - 2) c = steps_[d] - 2;
      cell_[d] = c;
      frac_[d] = u - static_cast<double>(c);
      base += c * stride_[d];
    }
    const size_t corners = size_t(1) << dims_;
    out->set_weighted(corners);
    for (size_t k = 0; k < corners; ++k) {
      int64_t index = base;
      double w = 1;
      for (size_t d = 0; d < dims_; ++d) {
        if (k & (size_t(1) << d)) {
          index += stride_[d];
          w *= frac_[d];
        } else {
          w *= 1 - frac_[d];
        }
      }
      out->indices[k] = index;
      out->weights[k] = w;
    }
  }

 private:
  mutable std::vector<int64_t> cell_;
  mutable std::vector<double> frac_;
};

class GaussianRbfProjector : public GridRbfProjector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    GridRbfProjector::request(role, config);
    config->push_back(CRP::Double("sigma", "Width of the basis functions, in grid spacings", 1).range(1e-9, 1e9));
    config->push_back(CRP::Double("cutoff", "Smallest activation of an active basis function", 0.001).range(1e-300, 1));
  }

  void configure(Configuration& config) override {
    GridRbfProjector::configure(config);
    sigma2_ = std::pow(config.get<double>("sigma"), 2);
    const double cutoff = config.get<double>("cutoff");
    radius2_ = -sigma2_ * std::log(cutoff);
    radius_ = std::sqrt(radius2_);
    lo_.resize(dims_);
    hi_.resize(dims_);
    at_.resize(dims_);
    span_ = static_cast<size_t>(2 * std::ceil(radius_) + 2);
    e2_.resize(dims_ * span_);
    factor_.resize(dims_ * span_);
    size_t box = 1;
    for (size_t d = 0; d < dims_; ++d) {
      box *= static_cast<size_t>(std::min<double>(static_cast<double>(steps_[d]), 2 * std::floor(radius_) + 2));
      if (box > (size_t(1) << 24))
        throw ConfigError("too many active Gaussian basis functions per input; lower 'sigma' or raise 'cutoff'", path());
    }
  }

  void project(const Vector& in, Projection* out) const override {
    locate(in);
    out->set_weighted(0);
    // Per dimension, the squared grid distances and Gaussian factors of the centers in range:
    // exp(-d^2 / sigma^2) is the product of the per-dimension factors.
    for (size_t d = 0; d < dims_; ++d) {
      const double u = grid_[d];
      if (std::isnan(u)) return;
      lo_[d] = std::max<int64_t>(0, static_cast<int64_t>(std::ceil(std::max(u - radius_, -1.0))));
      hi_[d] = std::min<int64_t>(steps_[d] - 1, static_cast<int64_t>(std::floor(std::min(u + radius_, 1e15))));
      if (lo_[d] > hi_[d]) return;
      at_[d] = lo_[d];
      double* e2 = &e2_[d * span_];
      double* f = &factor_[d * span_];
      for (int64_t c = lo_[d]; c <= hi_[d]; ++c) {
        const double e = u - static_cast<double>(c);
        e2[c - lo_[d]] = e * e;
        f[c - lo_[d]] = std::exp(-e * e / sigma2_);
      }
    }
    while (true) {
      double d2 = 0, w = 1;
      int64_t index = 0;
      for (size_t d = 0; d < dims_; ++d) {
        const size_t k = d * span_ + static_cast<size_t>(at_[d] - lo_[d]);
        d2 += e2_[k];
        w *= factor_[k];
        index += at_[d] * stride_[d];
      }
      if (d2 < radius2_) {
        out->indices.push_back(index);  // capacity is kept between calls
        out->weights.push_back(w);
      }
      size_t d = 0;
      while (d < dims_ && ++at_[d] > hi_[d]) at_[d] = lo_[d], ++d;
      if (d == dims_) break;
    }
  }

 private:
  double sigma2_ = 1, radius2_ = 0, radius_ = 0;
  size_t span_ = 1;
  mutable std::vector<int64_t> lo_, hi_, at_;
  mutable std::vector<double> e2_, factor_;
};

GRL_REGISTER_TYPE(TriangleRbfProjector, "projector/rbf",
                  "Projection on a grid of triangular radial basis functions", "projector/rbf/triangle");
GRL_REGISTER_TYPE(GaussianRbfProjector, "projector/rbf/gauss",
                  "Projection on a grid of Gaussian radial basis functions", "projector/rbf/gaussian");

}  // namespace
}  // namespace grl
