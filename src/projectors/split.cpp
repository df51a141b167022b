// projector/split: splits the feature space into distinct sets, one per discrete value of some
// input dimensions. The dimensions marked 1 in `index` are discretized by `discretizer` into a set
// number s; the other dimensions are projected by `projector` (downstream memory m), and its
// feature indices are moved to s * m, so every set has its own parameters (e.g. one tile coding
// per discrete mode). The provided memory is m times the number of sets. Dense downstream
// projections become weighted index projections.
//
// The downstream memory is the downstream projector's own `memory`; the provided `memory` is the
// resulting size (the reference also declared a requested parameter of that name).
#include <algorithm>

#include "grl/core/text.h"
#include "grl/discretizers/discretizer.h"
#include "grl/projectors/projector.h"
#include "projector_util.h"

namespace grl {
namespace {

class SplitProjector : public Projector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("index", "Binary vector that specifies which dimensions to use as index", Vector()));
    config->push_back(CRP::Obj("discretizer", "discretizer", "Determines the distinct set based on the index dimensions"));
    config->push_back(CRP::Obj("projector", projector_util::downstream_type(role), "Downstream projector"));
    config->push_back(CRP::Provided("memory", "int.memory", "Resulting feature vector size"));
  }

  void configure(Configuration& config) override {
    const Vector index = config.get<Vector>("index");
    discretizer_ = &config.require<Discretizer>("discretizer");
    downstream_ = &config.require<Projector>("projector");
    if (index.size() == 0) throw ConfigError("'index' is empty; mark the index dimensions with 1", path());
    index_dims_.clear();
    feature_dims_.clear();
    for (Eigen::Index i = 0; i < index.size(); ++i) {
      if (index[i] != 0 && index[i] != 1)
        throw ConfigError("'index' must hold 0 or 1 per input dimension, found " + text::format_vector(index), path());
      (index[i] == 1 ? index_dims_ : feature_dims_).push_back(i);
    }
    if (index_dims_.empty()) throw ConfigError("'index' marks no dimension", path());
    sets_ = discretizer_->size();
    downstream_memory_ = downstream_->memory();
    if (downstream_memory_ == 0)
      throw ConfigError("the downstream projector does not state its memory (feature count)", path());
    key_.resize(static_cast<Eigen::Index>(index_dims_.size()));
    rest_.resize(static_cast<Eigen::Index>(feature_dims_.size()));
    config.set("memory", static_cast<int64_t>(memory()));
  }

  size_t memory() const override { return sets_ * downstream_memory_; }

  void project(const Vector& in, Projection* out) const override {
    projector_util::check_size(in, static_cast<Eigen::Index>(index_dims_.size() + feature_dims_.size()), path());
    for (size_t k = 0; k < index_dims_.size(); ++k) key_[static_cast<Eigen::Index>(k)] = in[index_dims_[k]];
    for (size_t k = 0; k < feature_dims_.size(); ++k) rest_[static_cast<Eigen::Index>(k)] = in[feature_dims_[k]];
    const int64_t shift = static_cast<int64_t>(discretizer_->discretize(key_) * downstream_memory_);
    downstream_->project(rest_, &inner_);
    if (inner_.kind == Projection::Kind::kDense) {
      out->set_weighted(static_cast<size_t>(inner_.dense.size()));
      for (Eigen::Index k = 0; k < inner_.dense.size(); ++k) {
        out->indices[static_cast<size_t>(k)] = shift + k;
        out->weights[static_cast<size_t>(k)] = inner_.dense[k];
      }
      return;
    }
    if (inner_.binary()) {
      out->set_index(inner_.indices.size());
    } else {
      out->set_weighted(inner_.indices.size());
      std::copy(inner_.weights.begin(), inner_.weights.end(), out->weights.begin());
    }
    for (size_t j = 0; j < inner_.indices.size(); ++j) {
      const int64_t i = inner_.indices[j];
      out->indices[j] = i == Projection::kInvalid ? i : i + shift;
    }
  }

 private:
  Discretizer* discretizer_ = nullptr;
  Projector* downstream_ = nullptr;
  std::vector<Eigen::Index> index_dims_, feature_dims_;
  size_t sets_ = 1, downstream_memory_ = 0;
  mutable Vector key_, rest_;
  mutable Projection inner_;
};

GRL_REGISTER_TYPE(SplitProjector, "projector/split", "Splits a feature vector into distinct sets");

}  // namespace
}  // namespace grl
