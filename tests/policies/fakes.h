// Hand-built components for unit tests of policies, samplers and agents: exact, transparent
// stand-ins for projectors, representations, observation models and importers, plus a helper
// that configures a registered type with some parameters given as objects.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "grl/core/configurable.h"
#include "grl/environments/observation_model.h"
#include "grl/misc/exporter.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"

namespace grl::testing {

// Configures a registered type: parameters from `values`, every other one at its default.
template <class T>
std::unique_ptr<T> make(const std::string& type, const Configuration& values, const std::string& path = "test",
                        uint64_t seed = 1) {
  const TypeInfo& info = Registry::instance().resolve(type);
  Configuration config;
  config.set_path(path);
  for (const ParamSpec& ps : info.request("")) {
    if (ps.provided()) continue;
    const Value* v = values.find(ps.name);
    config.set(ps.name, v ? *v : ps.default_value);
  }
  std::unique_ptr<Configurable> c = info.create();
  c->attach(&info, path, "", seed);
  c->set_configuration(config);
  c->configure(c->mutable_configuration());
  T* t = dynamic_cast<T*>(c.get());
  if (t == nullptr) throw Error(type + " is not of the requested kind");
  c.release();
  return std::unique_ptr<T>(t);
}

// A dense projection equal to the input.
class IdentityProjector : public Projector {
 public:
  void project(const Vector& in, Projection* out) const override {
    out->set_dense(in.size());
    out->dense = in;
  }
  size_t memory() const override { return 0; }
};

// value(p) = f(p.dense); updates add to a per-input table on top of f.
class FunctionRepresentation : public Representation {
 public:
  explicit FunctionRepresentation(std::function<double(const Vector&)> f = nullptr, size_t outputs = 1)
      : f_(std::move(f)), outputs_(outputs) {}
  size_t outputs() const override { return outputs_; }
  void read(const Projection& p, Vector* result) const override {
    result->setConstant(static_cast<Eigen::Index>(outputs_), value(p));
  }
  double value(const Projection& p) const override {
    const double base = f_ ? f_(p.dense) : 0.0;
    if (table_.empty()) return base;  // no lookup key to build (keeps reads allocation-free)
    auto it = table_.find(key(p));
    return base + (it == table_.end() ? 0.0 : it->second);
  }
  void update(const Projection& p, const Vector& delta) override { update(p, delta[0]); }
  void update(const Projection& p, double delta) override { table_[key(p)] += delta; }
  std::function<double(const Vector&)> f_;

 private:
  static std::vector<double> key(const Projection& p) {
    return std::vector<double>(p.dense.data(), p.dense.data() + p.dense.size());
  }
  size_t outputs_;
  std::map<std::vector<double>, double> table_;
};

// next = obs + action (first dimension), reward = -|action|, absorbing beyond `limit`.
class ShiftModel : public ObservationModel {
 public:
  double limit = 10;
  bool fail = false;
  int calls = 0;
  double step(const Observation& obs, const Vector& action, Observation* next, double* reward,
              int* terminal) override {
    ++calls;
    if (fail) {
      next->v.resize(0);
      return 0;
    }
    next->v = obs.v;
    next->v[0] += action[0];
    *reward = -std::abs(action[0]);
    *terminal = next->v[0] > limit ? 2 : 0;
    return 1;
  }
};

// Rows given in the constructor, one vector per row.
class TableImporter : public Importer {
 public:
  explicit TableImporter(std::vector<Vector> rows) : rows_(std::move(rows)) {}
  void init(const std::vector<std::string>& fields) override {}
  void open(const std::string& variant) override { next_ = 0; }
  bool read(std::vector<Vector>* values) override {
    if (next_ >= rows_.size()) return false;
    values->assign(1, rows_[next_++]);
    return true;
  }

 private:
  std::vector<Vector> rows_;
  size_t next_ = 0;
};

inline Vector vec(std::initializer_list<double> v) {
  Vector out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

}  // namespace grl::testing
