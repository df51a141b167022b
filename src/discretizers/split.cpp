// discretizer/split: the points of two discretizers one after the other (all of discretizer1's,
// then discretizer2's). With identify = -1 (1) every point gets an extra first (last) element,
// 0 for discretizer1's points and 1 for discretizer2's, so that e.g. projector/split can tell
// them apart; identify = 0 adds nothing.
#include <cmath>

#include "grl/discretizers/discretizer.h"

namespace grl {
namespace {

class SplitDiscretizer : public Discretizer {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("identify", "Identify active discretizer before (-1) or after (1) value", 0).range(-1, 1));
    config->push_back(CRP::Obj("discretizer1", "discretizer", "First discretizer"));
    config->push_back(CRP::Obj("discretizer2", "discretizer", "Second discretizer"));
  }

  void configure(Configuration& config) override {
    identify_ = config.get<int>("identify");
    parts_[0] = &config.require<Discretizer>("discretizer1");
    parts_[1] = &config.require<Discretizer>("discretizer2");
  }

  const std::vector<Vector>& options(const Vector& point) override {
    size_t total = 0;
    const std::vector<Vector>* lists[2];
    for (int i = 0; i < 2; ++i) {
      lists[i] = &parts_[i]->options(point);
      total += lists[i]->size();
    }
    points_.resize(total);
    size_t k = 0;
    for (int i = 0; i < 2; ++i) {
      for (const Vector& p : *lists[i]) {
        Vector& out = points_[k++];
        const Eigen::Index n = p.size() + (identify_ != 0 ? 1 : 0);
        if (out.size() != n) out.resize(n);
        if (identify_ < 0) {
          out[0] = i;
          out.tail(p.size()) = p;
        } else if (identify_ > 0) {
          out.head(p.size()) = p;
          out[p.size()] = i;
        } else {
          out = p;
        }
      }
    }
    first_size_ = lists[0]->size();
    return points_;
  }

  size_t size() const override { return parts_[0]->size() + parts_[1]->size(); }

  size_t discretize(const Vector& v) const override {
    if (identify_ != 0) {
      const double id = identify_ < 0 ? v[0] : v[v.size() - 1];
      const Vector rest = identify_ < 0 ? Vector(v.tail(v.size() - 1)) : Vector(v.head(v.size() - 1));
      if (id >= 0.5) return parts_[0]->size() + parts_[1]->discretize(rest);
      return parts_[0]->discretize(rest);
    }
    // Without identification: the nearest of the two candidates.
    const size_t a = parts_[0]->discretize(v), b = parts_[1]->discretize(v);
    const double da = distance(0, a, v), db = distance(1, b, v);
    return db < da ? parts_[0]->size() + b : a;
  }

 private:
  double distance(int part, size_t index, const Vector& v) const {
    const std::vector<Vector>& p = parts_[part]->options(v);
    if (index >= p.size() || p[index].size() != v.size()) return kInf;
    return (p[index] - v).squaredNorm();
  }

  int identify_ = 0;
  Discretizer* parts_[2] = {nullptr, nullptr};
  std::vector<Vector> points_;
  size_t first_size_ = 0;
};

GRL_REGISTER_TYPE(SplitDiscretizer, "discretizer/split", "Compound discretizer");

}  // namespace
}  // namespace grl
