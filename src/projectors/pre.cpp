// Preprojectors (projector/pre/*): transform the input element-wise, then pass it to a downstream
// projector. The memory is the downstream projector's.
//
// * pre/normalizing: s = (x - input_min) / (input_max - input_min), so the box maps to [0, 1]^D.
// * pre/peaked: normalizes as above, then warps every dimension with peaking factor p:
//   u = 2s - 1 in [-1, 1], u' = u (1 + p) / (1 + p |u|), output (u' + 1) / 2. The map is monotone,
//   keeps 0, 1 and the center, and has slope 1 + p at the center and 1 / (1 + p) at the edges:
//   "extra resolution factor around center (offset by 1/factor at edges)". p = 0 is normalizing.
// * pre/scaling: x * scaling, element-wise.
//
// With several variants (Q policies) the shared input is transformed once and the downstream
// projector's own multi-variant projection is used.
#include <cmath>

#include "grl/core/text.h"
#include "grl/projectors/projector.h"
#include "projector_util.h"

namespace grl {
namespace {

class PreProjector : public Projector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("projector", projector_util::downstream_type(role), "Downstream projector"));
  }

  void configure(Configuration& config) override { downstream_ = &config.require<Projector>("projector"); }

  size_t memory() const override { return downstream_->memory(); }

  void project(const Vector& in, Projection* out) const override {
    check(in, 0);
    transform(in, 0, &in_);
    downstream_->project(in_, out);
  }

  void project(const Vector& in, const std::vector<Vector>& variants,
               std::vector<Projection>* out) const override {
    // Exactly variants.size() transformed variants; same count as last time = no allocation.
    if (variants_.size() != variants.size()) variants_.resize(variants.size());
    for (size_t k = 0; k < variants.size(); ++k) {
      if (dims() != 0 && static_cast<size_t>(in.size() + variants[k].size()) != dims())
        check(projector_util::join(in, variants[k], &joined_), 0);
      transform(variants[k], static_cast<size_t>(in.size()), &variants_[k]);
    }
    transform(in, 0, &in_);
    downstream_->project(in_, variants_, out);
  }

 protected:
  // Transforms x, whose first element is input dimension `from`, into out.
  virtual void transform(const Vector& x, size_t from, Vector* out) const = 0;
  // Expected number of input dimensions (0: any).
  virtual size_t dims() const = 0;

  void check(const Vector& in, size_t) const {
    if (dims() != 0) projector_util::check_size(in, static_cast<Eigen::Index>(dims()), path());
  }

  Projector* downstream_ = nullptr;
  mutable Vector in_, joined_;
  mutable std::vector<Vector> variants_;
};

class NormalizingPreProjector : public PreProjector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("input_min", projector_util::limit_type(role, "min"),
                               "Lower input dimension limit (for scaling)", Vector()).system());
    config->push_back(CRP::Vec("input_max", projector_util::limit_type(role, "max"),
                               "Upper input dimension limit (for scaling)", Vector()).system());
    PreProjector::request(role, config);
  }

  void configure(Configuration& config) override {
    PreProjector::configure(config);
    projector_util::read_limits(config, path(), &min_, &max_);
    scale_ = (max_ - min_).cwiseInverse();
  }

 protected:
  size_t dims() const override { return static_cast<size_t>(min_.size()); }

  void transform(const Vector& x, size_t from, Vector* out) const override {
    if (out->size() != x.size()) out->resize(x.size());
    const Eigen::Index f = static_cast<Eigen::Index>(from);
    *out = (x - min_.segment(f, x.size())).cwiseProduct(scale_.segment(f, x.size()));
  }

  Vector min_, max_, scale_;
};

class PeakedPreProjector : public NormalizingPreProjector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("peaking", "Extra resolution factor around center (offset by 1/factor at edges)", Vector()));
    NormalizingPreProjector::request(role, config);
  }

  void configure(Configuration& config) override {
    NormalizingPreProjector::configure(config);
    peaking_ = config.get<Vector>("peaking");
    if (peaking_.size() == 1) peaking_ = Vector::Constant(min_.size(), peaking_[0]);
    if (peaking_.size() != min_.size())
      throw ConfigError("'peaking' should have 1 or " + std::to_string(min_.size()) + " elements, found " +
                            text::format_vector(peaking_),
                        path());
    for (Eigen::Index i = 0; i < peaking_.size(); ++i)
      if (!(peaking_[i] >= 0))
        throw ConfigError("'peaking' must be non-negative, found " + text::format_vector(peaking_), path());
  }

 protected:
  void transform(const Vector& x, size_t from, Vector* out) const override {
    NormalizingPreProjector::transform(x, from, out);
    for (Eigen::Index i = 0; i < out->size(); ++i) {
      const double p = peaking_[static_cast<Eigen::Index>(from) + i];
      const double u = 2 * (*out)[i] - 1;
      (*out)[i] = (u * (1 + p) / (1 + p * std::fabs(u)) + 1) / 2;
    }
  }

  Vector peaking_;
};

class ScalingPreProjector : public PreProjector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("scaling", "Scaling vector", Vector()));
    PreProjector::request(role, config);
  }

  void configure(Configuration& config) override {
    PreProjector::configure(config);
    scaling_ = config.get<Vector>("scaling");
    if (scaling_.size() == 0) throw ConfigError("'scaling' is empty; give one factor per input dimension", path());
  }

 protected:
  size_t dims() const override { return static_cast<size_t>(scaling_.size()); }

  void transform(const Vector& x, size_t from, Vector* out) const override {
    if (out->size() != x.size()) out->resize(x.size());
    *out = x.cwiseProduct(scaling_.segment(static_cast<Eigen::Index>(from), x.size()));
  }

  Vector scaling_;
};

GRL_REGISTER_TYPE(NormalizingPreProjector, "projector/pre/normalizing",
                  "Preprocesses projection onto a normalized [0, 1] vector", "projector/normalizing");
GRL_REGISTER_TYPE(PeakedPreProjector, "projector/pre/peaked",
                  "Preprocesses projection for more resolution around center");
GRL_REGISTER_TYPE(ScalingPreProjector, "projector/pre/scaling", "Preprocesses projection onto a scaled vector");

}  // namespace
}  // namespace grl
