// projector/grid/index and projector/grid/position: a discretizer's grid over the input space.
//
// grid/index projects onto one binary feature, the linear index of the nearest grid point (as the
// discretizer numbers them: first dimension fastest for discretizer/uniform), so a linear
// representation over it is a table. grid/position projects onto the coordinates of that point
// (a dense vector), e.g. to feed a snapped input to another approximator.
#include <algorithm>

#include "grl/discretizers/discretizer.h"
#include "grl/projectors/projector.h"
#include "projector_util.h"

namespace grl {
namespace {

class GridProjector : public Projector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("discretizer", "discretizer.observation", "Discretizer"));
    config->push_back(CRP::Provided("memory", "int.memory", "Grid size"));
  }

  void configure(Configuration& config) override {
    discretizer_ = &config.require<Discretizer>("discretizer");
    size_ = discretizer_->size();
    if (size_ == 0) throw ConfigError("the discretizer has no points", path());
    const std::vector<Vector>& points = discretizer_->options(Vector());
    points_.assign(points.begin(), points.end());
    config.set("memory", static_cast<int64_t>(provided_memory()));
  }

  size_t memory() const override { return provided_memory(); }

 protected:
  virtual size_t provided_memory() const { return size_; }
  size_t index(const Vector& in) const {
    if (!points_.empty() && in.size() != points_[0].size())
      projector_util::check_size(in, points_[0].size(), path());
    return discretizer_->discretize(in);
  }

  Discretizer* discretizer_ = nullptr;
  size_t size_ = 0;
  std::vector<Vector> points_;
};

class GridIndexProjector : public GridProjector {
 public:
  void project(const Vector& in, Projection* out) const override {
    out->set_index(1);
    out->indices[0] = static_cast<int64_t>(index(in));
  }
};

class GridPositionProjector : public GridProjector {
 public:
  void project(const Vector& in, Projection* out) const override {
    const Vector& p = points_[index(in)];
    out->set_dense(p.size());
    out->dense = p;
  }

 protected:
  // The output has one entry per input dimension; the grid size is provided as in the manual,
  // but never less than that, so a linear representation sized by it can always read the output.
  size_t provided_memory() const override {
    return std::max(size_, points_.empty() ? size_t(0) : static_cast<size_t>(points_[0].size()));
  }
};

GRL_REGISTER_TYPE(GridIndexProjector, "projector/grid/index",
                  "Discretizes continuous input to a linear grid index", "projector/grid");
GRL_REGISTER_TYPE(GridPositionProjector, "projector/grid/position",
                  "Discretizes continuous input to a grid center position");

}  // namespace
}  // namespace grl
