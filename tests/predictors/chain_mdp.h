// A tiny chain MDP for checking update rules by hand: states 0, 1, 2 (one-dimensional
// observations) and actions 0, 1 (or any real number: the action tile is floor(a)). Tile coding
// with one tiling of width 1 makes every representation a table, so a read is the single
// parameter of the tile and an update adds to it: expected values can be computed by hand.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>

#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"
#include "support/test_util.h"

namespace grl::testing {

// YAML for the shared tabular pieces: projectors `state` (s) and `pair` (s, a), a
// representation factory (rep(name, outputs)), traces and the action discretizer {0, 1}.
inline std::string chain_yaml() {
  return R"(
state: {type: projector/tile_coding, tilings: 1, memory: 65536, resolution: [1]}
pair: {type: projector/tile_coding, tilings: 1, memory: 65536, resolution: [1, 1]}
actions: {type: discretizer/uniform, min: [0], max: [1], steps: [2]}
)";
}

inline std::string rep(const std::string& name, int outputs = 1) {
  return name +
         ": {type: representation/parameterized/linear, init_min: [0], init_max: [0], memory: "
         "65536, outputs: " +
         std::to_string(outputs) + "}\n";
}

inline Vector vec(std::initializer_list<double> xs) {
  Vector v(static_cast<Eigen::Index>(xs.size()));
  Eigen::Index i = 0;
  for (double x : xs) v[i++] = x;
  return v;
}

inline Transition transition(double s, std::initializer_list<double> a, double r, double s2,
                             std::initializer_list<double> a2, bool terminal = false,
                             double tau = 1) {
  Transition t;
  t.prev_obs = vec({s});
  t.prev_action = vec(a);
  t.reward = r;
  t.obs = vec({s2});
  t.action = vec(a2);
  t.terminal = terminal;
  t.tau = tau;
  return t;
}

// Reads and sets table entries of the representations in a built chain configuration.
class Chain {
 public:
  explicit Chain(const std::string& yaml, uint64_t seed = 0)
      : tree_(build(chain_yaml() + yaml, seed)) {
    state_ = tree_->get<Projector>("state");
    pair_ = tree_->get<Projector>("pair");
  }

  ConfigTree& tree() { return *tree_; }
  Predictor& predictor(const std::string& path = "predictor") {
    auto* p = tree_->get<Predictor>(path);
    EXPECT_NE(p, nullptr) << path;
    return *p;
  }
  Representation& representation(const std::string& name) {
    auto* r = tree_->get<Representation>(name);
    EXPECT_NE(r, nullptr) << name;
    return *r;
  }

  // Output `o` of representation `name` at state s (V, actor) or at (s, a) (Q).
  double v(const std::string& name, double s, size_t o = 0) { return read(name, project(s), o); }
  double q(const std::string& name, double s, double a, size_t o = 0) {
    return read(name, project(s, a), o);
  }
  void set_v(const std::string& name, double s, double value, size_t o = 0) {
    write(name, project(s), value, o);
  }
  void set_q(const std::string& name, double s, double a, double value, size_t o = 0) {
    write(name, project(s, a), value, o);
  }

  // The tiles of the states and state-action pairs used in a test are all different.
  void expect_distinct_tiles() {
    std::set<int64_t> seen;
    for (double s : {0.0, 1.0, 2.0}) {
      ASSERT_TRUE(seen.insert(project(s).indices[0]).second);
    }
    std::set<int64_t> pairs;
    for (double s : {0.0, 1.0, 2.0})
      for (double a : {0.0, 1.0, 2.0}) ASSERT_TRUE(pairs.insert(project(s, a).indices[0]).second);
  }

 private:
  Projection project(double s) {
    Projection p;
    state_->project(vec({s}), &p);
    return p;
  }
  Projection project(double s, double a) {
    Projection p;
    pair_->project(vec({s, a}), &p);
    return p;
  }
  double read(const std::string& name, const Projection& p, size_t o) {
    Vector out;
    representation(name).read(p, &out);
    return out[static_cast<Eigen::Index>(o)];
  }
  void write(const std::string& name, const Projection& p, double value, size_t o) {
    Representation& r = representation(name);
    Vector out;
    r.read(p, &out);
    Vector delta = Vector::Zero(out.size());
    delta[static_cast<Eigen::Index>(o)] = value - out[static_cast<Eigen::Index>(o)];
    r.update(p, delta);
  }

  std::unique_ptr<ConfigTree> tree_;
  Projector* state_ = nullptr;
  Projector* pair_ = nullptr;
};

}  // namespace grl::testing
