// projector/multi: combines two projections.
//
// dim = -1 (union): the features of projector1 followed by those of projector2, whose indices are
// offset by the memory of projector1 (`memories`[0], else projector1's own memory). dim >= 0: the
// input element `dim` is an indicator that selects one of the two (below 0.5: projector1, else
// projector2 with the same offset), e.g. to keep separate approximators per mode.
//
// Two binary index projections combine into a binary one (a linear representation then reads the
// mean over all indices); two dense ones into a dense one when projector1's memory equals its
// output size; anything else into a weighted index projection (binary entries get weight 1).
#include <algorithm>
#include <cmath>

#include "grl/core/text.h"
#include "grl/projectors/projector.h"
#include "projector_util.h"

namespace grl {
namespace {

class MultiProjector : public Projector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("dim", "Indicator dimension (-1=union)", -1).range(-1, 1000000));
    config->push_back(CRP::Obj("projector1", projector_util::downstream_type(role), "First downstream projector"));
    config->push_back(CRP::Obj("projector2", projector_util::downstream_type(role), "Second downstream projector"));
    config->push_back(CRP::Vec("memories", "vector.memory", "Memory of downstream projectors", Vector()));
    config->push_back(CRP::Provided("memory", "int.memory", "Feature vector size"));
  }

  void configure(Configuration& config) override {
    dim_ = config.get<int>("dim");
    p1_ = &config.require<Projector>("projector1");
    p2_ = &config.require<Projector>("projector2");
    const Vector memories = config.get<Vector>("memories");
    if (memories.size() != 0 && memories.size() != 2)
      throw ConfigError("'memories' should have 2 elements, found " + text::format_vector(memories), path());
    for (Eigen::Index i = 0; i < memories.size(); ++i)
      if (memories[i] < 0 || memories[i] != std::floor(memories[i]))
        throw ConfigError("'memories' must be non-negative integers, found " + text::format_vector(memories), path());
    m1_ = memories.size() ? static_cast<size_t>(memories[0]) : p1_->memory();
    m2_ = memories.size() ? static_cast<size_t>(memories[1]) : p2_->memory();
    config.set("memory", static_cast<int64_t>(m1_ + m2_));
  }

  size_t memory() const override { return m1_ + m2_; }

  void project(const Vector& in, Projection* out) const override {
    if (dim_ >= 0) {
      if (dim_ >= in.size())
        throw ConfigError("indicator dimension " + std::to_string(dim_) + " is outside the input (" +
                              std::to_string(in.size()) + " dimensions)",
                          path());
      if (in[dim_] < 0.5) {
        p1_->project(in, out);
      } else {
        p2_->project(in, &a_);
        offset(a_, m1_, out);
      }
      return;
    }
    p1_->project(in, &a_);
    p2_->project(in, &b_);
    combine(a_, b_, out);
  }

  void project(const Vector& in, const std::vector<Vector>& variants,
               std::vector<Projection>* out) const override {
    if (dim_ >= 0) {
      Projector::project(in, variants, out);
      return;
    }
    projector_util::reserve(out, variants.size());
    p1_->project(in, variants, &as_);
    p2_->project(in, variants, &bs_);
    for (size_t k = 0; k < variants.size(); ++k) combine(as_[k], bs_[k], &(*out)[k]);
  }

 private:
  // Dense projections as (index, weight) entries.
  static size_t count(const Projection& p) {
    return p.kind == Projection::Kind::kDense ? static_cast<size_t>(p.dense.size()) : p.indices.size();
  }
  static void copy_weighted(const Projection& p, size_t shift, size_t at, Projection* out) {
    if (p.kind == Projection::Kind::kDense) {
      for (Eigen::Index k = 0; k < p.dense.size(); ++k) {
        out->indices[at + static_cast<size_t>(k)] = static_cast<int64_t>(shift) + k;
        out->weights[at + static_cast<size_t>(k)] = p.dense[k];
      }
      return;
    }
    for (size_t j = 0; j < p.indices.size(); ++j) {
      const int64_t i = p.indices[j];
      out->indices[at + j] = i == Projection::kInvalid ? i : i + static_cast<int64_t>(shift);
      out->weights[at + j] = p.weights.empty() ? 1.0 : p.weights[j];
    }
  }

  static void offset(const Projection& p, size_t shift, Projection* out) {
    if (p.binary()) {
      out->set_index(p.indices.size());
      for (size_t j = 0; j < p.indices.size(); ++j) {
        const int64_t i = p.indices[j];
        out->indices[j] = i == Projection::kInvalid ? i : i + static_cast<int64_t>(shift);
      }
      return;
    }
    out->set_weighted(count(p));
    copy_weighted(p, shift, 0, out);
  }

  void combine(const Projection& a, const Projection& b, Projection* out) const {
    if (a.binary() && b.binary()) {
      out->set_index(a.indices.size() + b.indices.size());
      std::copy(a.indices.begin(), a.indices.end(), out->indices.begin());
      for (size_t j = 0; j < b.indices.size(); ++j) {
        const int64_t i = b.indices[j];
        out->indices[a.indices.size() + j] = i == Projection::kInvalid ? i : i + static_cast<int64_t>(m1_);
      }
      return;
    }
    if (a.kind == Projection::Kind::kDense && b.kind == Projection::Kind::kDense &&
        (m1_ == static_cast<size_t>(a.dense.size()) || m1_ == 0)) {
      out->set_dense(a.dense.size() + b.dense.size());
      out->dense.head(a.dense.size()) = a.dense;
      out->dense.tail(b.dense.size()) = b.dense;
      return;
    }
    const size_t shift = m1_ == 0 && a.kind == Projection::Kind::kDense ? static_cast<size_t>(a.dense.size()) : m1_;
    out->set_weighted(count(a) + count(b));
    copy_weighted(a, 0, 0, out);
    copy_weighted(b, shift, count(a), out);
  }

  int dim_ = -1;
  Projector* p1_ = nullptr;
  Projector* p2_ = nullptr;
  size_t m1_ = 0, m2_ = 0;
  mutable Projection a_, b_;
  mutable std::vector<Projection> as_, bs_;
};

GRL_REGISTER_TYPE(MultiProjector, "projector/multi", "Combines multiple projections");

}  // namespace
}  // namespace grl
