// predictor/sarsa (algorithm facts B.3, B.4) on a two-state, two-action chain with a table
// projector (one feature per state-action pair), against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"
#include "support/test_util.h"

namespace grl {
namespace {

// Input [s, a] with s, a in {0, 1} -> the single feature 2 s + a.
class TableProjector : public Projector {
 public:
  void project(const Vector& in, Projection* out) const override {
    out->set_index(1);
    out->indices[0] = static_cast<int64_t>(std::lround(in[0]) * 2 + std::lround(in[1]));
  }
  size_t memory() const override { return 4; }
};
GRL_REGISTER_TYPE(TableProjector, "projector/comp_test_sarsa_table",
                  "Test-only one-hot (s, a) table");

// alpha 0.5, gamma 0.9, lambda 0.8 (gamma lambda = 0.72); every Q starts at 1.
std::unique_ptr<ConfigTree> chain(const std::string& trace = "replacing", double lambda = 0.8) {
  return testing::build(
      "projector: {type: projector/comp_test_sarsa_table}\n"
      "representation:\n"
      "  type: representation/parameterized/linear\n"
      "  memory: 4\n"
      "  init_min: [1]\n"
      "  init_max: [1]\n"
      "predictor:\n"
      "  type: predictor/sarsa\n"
      "  alpha: 0.5\n"
      "  gamma: 0.9\n"
      "  lambda: " +
      std::to_string(lambda) +
      "\n"
      "  projector: projector\n"
      "  representation: representation\n" +
      (trace.empty() ? "" : "  trace: {type: trace/enumerated/" + trace + "}\n"));
}

struct Chain {
  std::unique_ptr<ConfigTree> tree;
  Predictor* predictor;
  Representation* q;

  explicit Chain(std::unique_ptr<ConfigTree> t)
      : tree(std::move(t)),
        predictor(tree->get<Predictor>("predictor")),
        q(tree->get<Representation>("representation")) {}

  double Q(int s, int a) const {
    Projection p;
    p.set_index(1);
    p.indices[0] = 2 * s + a;
    return q->value(p);
  }
  // (s, a) --r--> (s2, a2); a2 < 0: absorbing end.
  void step(int s, int a, double r, int s2, int a2, double tau = 1) {
    Transition t;
    t.prev_obs = Vector::Constant(1, s);
    t.prev_action = Vector::Constant(1, a);
    t.reward = r;
    t.tau = tau;
    t.obs = Vector::Constant(1, s2);
    t.terminal = a2 < 0;
    t.action = Vector::Constant(1, a2 < 0 ? 0 : a2);
    predictor->update(t);
  }
};

TEST(Sarsa, TwoStateChainWithReplacingTraceAndAbsorbingEnd) {
  Chain c(chain());
  ASSERT_NE(c.predictor, nullptr);
  // 1. (s0, a0) r=1 -> (s1, a1): delta = 1 + 0.9 * 1 - 1 = 0.9; Q(0,0) = 1 + 0.45 = 1.45.
  c.step(0, 0, 1, 1, 1);
  EXPECT_NEAR(c.Q(0, 0), 1.45, 1e-12);
  EXPECT_NEAR(c.Q(1, 1), 1.0, 1e-12);
  // 2. (s1, a1) r=0 -> (s0, a0): delta = 0.9 * 1.45 - 1 = 0.305;
  //    Q(1,1) = 1 + 0.5 * 0.305 = 1.1525; trace: Q(0,0) += 0.5 * 0.305 * 0.72 = 0.1098 -> 1.5598.
  c.step(1, 1, 0, 0, 0);
  EXPECT_NEAR(c.Q(1, 1), 1.1525, 1e-12);
  EXPECT_NEAR(c.Q(0, 0), 1.5598, 1e-12);
  // 3. (s0, a0) r=-1 -> (s1, a0): delta = -1 + 0.9 * 1 - 1.5598 = -1.6598;
  //    direct: Q(0,0) += 0.5 * -1.6598 = -0.8299 -> 0.7299;
  //    trace: Q(1,1) (weight 1) += 0.5 * -1.6598 * 0.72 = -0.597528 -> 0.554972;
  //           Q(0,0) (its older visit, weight 0.72) += 0.5 * -1.6598 * 0.72 * 0.72 = -0.43022016
  //           -> 0.29967984 (the replacement comes after this step's update).
  c.step(0, 0, -1, 1, 0);
  EXPECT_NEAR(c.Q(0, 0), 0.29967984, 1e-12);
  EXPECT_NEAR(c.Q(1, 1), 0.554972, 1e-12);
  EXPECT_NEAR(c.Q(1, 0), 1.0, 1e-12);
  // 4. (s1, a0) r=2 -> absorbing: target = 2 (no bootstrap), delta = 2 - 1 = 1;
  //    Q(1,0) = 1.5; trace: Q(0,0) (latest visit, weight 1) += 0.5 * 0.72 = 0.36 -> 0.65967984;
  //    Q(1,1) (weight 0.72) += 0.5 * 0.72 * 0.72 = 0.2592 -> 0.814172; the older visit of (0,0)
  //    was replaced and gives nothing.
  c.step(1, 0, 2, 0, -1);
  EXPECT_NEAR(c.Q(1, 0), 1.5, 1e-12);
  EXPECT_NEAR(c.Q(0, 0), 0.65967984, 1e-12);
  EXPECT_NEAR(c.Q(1, 1), 0.814172, 1e-12);
  EXPECT_NEAR(c.Q(0, 1), 1.0, 1e-12);
  // A new episode: finalize() clears the trace, so only the direct update happens.
  c.predictor->finalize();
  c.step(0, 1, 0, 0, 1);  // delta = 0.9 * 1 - 1 = -0.1
  EXPECT_NEAR(c.Q(0, 1), 0.95, 1e-12);
  EXPECT_NEAR(c.Q(1, 0), 1.5, 1e-12);
  EXPECT_NEAR(c.Q(0, 0), 0.65967984, 1e-12);
}

TEST(Sarsa, AccumulatingTraceKeepsTheOlderVisit) {
  Chain c(chain("accumulating"));
  c.step(0, 0, 1, 1, 1);
  c.step(1, 1, 0, 0, 0);
  c.step(0, 0, -1, 1, 0);
  // Same as the replacing case up to here.
  EXPECT_NEAR(c.Q(0, 0), 0.29967984, 1e-12);
  c.step(1, 0, 2, 0, -1);
  // Now the older visit of (0,0) (weight 0.72^2) also receives 0.5 * 1 * 0.72^3 = 0.186624.
  EXPECT_NEAR(c.Q(0, 0), 0.65967984 + 0.186624, 1e-12);
  EXPECT_NEAR(c.Q(1, 1), 0.814172, 1e-12);
}

TEST(Sarsa, RepeatedPairGetsOnePlusGammaLambdaOnce) {
  Chain c(chain());
  // 1. (0,0) -> (0,0): delta = 0.9 - 1 = -0.1; Q = 0.95.
  c.step(0, 0, 0, 0, 0);
  EXPECT_NEAR(c.Q(0, 0), 0.95, 1e-12);
  // 2. delta = 0.9 * 0.95 - 0.95 = -0.095; direct -0.0475 plus the trace's -0.0342 = 0.8683.
  c.step(0, 0, 0, 0, 0);
  EXPECT_NEAR(c.Q(0, 0), 0.8683, 1e-12);
  // 3. delta = 0.9 * 0.8683 - 0.8683 = -0.08683; the replaced visits count once:
  //    0.8683 + 0.5 * -0.08683 * (1 + 0.72) = 0.7936262.
  c.step(0, 0, 0, 0, 0);
  EXPECT_NEAR(c.Q(0, 0), 0.7936262, 1e-12);
}

TEST(Sarsa, StepTimeDiscountsAsGammaToTheTau) {
  Chain c(chain());
  c.step(0, 0, 0, 1, 1, 2.0);  // delta = 0.81 * 1 - 1 = -0.19; Q(0,0) = 0.905
  EXPECT_NEAR(c.Q(0, 0), 0.905, 1e-12);
  c.step(1, 1, 1, 1, 0, 2.0);  // delta = 1 + 0.81 - 1 = 0.81; trace decay 0.72^2 = 0.5184
  EXPECT_NEAR(c.Q(1, 1), 1.405, 1e-12);
  EXPECT_NEAR(c.Q(0, 0), 0.905 + 0.5 * 0.81 * 0.5184, 1e-12);
}

TEST(Sarsa, LambdaZeroIsOneStepSarsa) {
  for (const std::string trace : {"replacing", ""}) {
    Chain c(chain(trace, 0));
    c.step(0, 0, 1, 1, 1);  // Q(0,0) = 1.45
    c.step(1, 1, 0, 0, 0);  // delta = 0.305: Q(1,1) = 1.1525, Q(0,0) unchanged
    EXPECT_NEAR(c.Q(0, 0), 1.45, 1e-12) << "trace '" << trace << "'";
    EXPECT_NEAR(c.Q(1, 1), 1.1525, 1e-12);
  }
}

TEST(Sarsa, LambdaWithoutATraceIsAConfigurationError) {
  const std::string e = testing::build_error(
      "projector: {type: projector/comp_test_sarsa_table}\n"
      "representation: {type: representation/parameterized/linear, memory: 4}\n"
      "predictor:\n"
      "  type: predictor/sarsa\n"
      "  lambda: 0.5\n"
      "  projector: projector\n"
      "  representation: representation\n");
  EXPECT_NE(e.find("predictor"), std::string::npos) << e;
  EXPECT_NE(e.find("trace"), std::string::npos) << e;
}

// Transition::next_read: SARSA takes Q(s', a') from the policy's read while it holds (the same
// projector and representation, and the representation's version unchanged), and reads it anew
// otherwise. Q starts at 1; the read offers 11 instead.
TEST(Sarsa, TakesThePolicysReadOfTheNextValueOnlyWhileItHolds) {
  struct Case {
    const char* what;
    bool used;
  };
  for (const Case& k : {Case{"valid", true}, Case{"stale version", false}, Case{"no version", false},
                        Case{"other projector", false}, Case{"other representation", false},
                        Case{"absorbing", false}}) {
    Chain c(chain());
    Transition t;
    t.prev_obs = Vector::Constant(1, 0);
    t.prev_action = Vector::Constant(1, 0);
    t.reward = 0;
    t.obs = Vector::Constant(1, 1);
    t.action = Vector::Constant(1, 1);
    const void* projector = c.tree->get<Projector>("projector");
    t.next_read = {projector, c.q, c.q->version(), 11.0};
    const std::string what = k.what;
    if (what == "stale version") {
      c.q->update(Projection(), 0.0);  // changes nothing but the version
    } else if (what == "no version") {
      t.next_read.version = 0;
    } else if (what == "other projector") {
      t.next_read.projector = c.q;
    } else if (what == "other representation") {
      t.next_read.representation = projector;
    } else if (what == "absorbing") {
      t.terminal = true;
    }
    c.predictor->update(t);
    // delta = 0 + 0.9 * 11 - 1 = 8.9 with the read, 0.9 - 1 = -0.1 without; absorbing: 0 - 1.
    const double expected = what == "absorbing" ? 0.5 : k.used ? 1 + 0.5 * 8.9 : 1 - 0.5 * 0.1;
    EXPECT_NEAR(c.Q(0, 0), expected, 1e-12) << what;
  }
}

TEST(Sarsa, AlphaIsOnline) {
  Chain c(chain());
  c.predictor->walk(Configuration{{"alpha", 0.1}});
  c.step(0, 0, 1, 1, 1);  // delta = 0.9: Q(0,0) = 1 + 0.09
  EXPECT_NEAR(c.Q(0, 0), 1.09, 1e-12);
}

}  // namespace
}  // namespace grl
