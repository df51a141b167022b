// agent/td and agent/fixed (algorithm facts B.7) with a recording predictor and a policy whose
// action shows the time it was asked at.
#include <gtest/gtest.h>

#include "grl/agents/agent.h"
#include "grl/policies/policy.h"
#include "grl/predictors/predictor.h"
#include "support/test_util.h"

namespace grl {
namespace {

// Action = [time, first observation element]; its chosen_read() offers the time as the value.
class ClockPolicy : public Policy {
 public:
  void act(double time, const Observation& in, Action* out) override {
    out->v = Vector(2);
    out->v << time, in.v[0];
    out->type = ActionType::kGreedy;
    time_ = time;
  }
  void chosen_read(Transition::ValueRead* out) const override { *out = {this, nullptr, 7, time_}; }

 private:
  double time_ = 0;
};
GRL_REGISTER_TYPE(ClockPolicy, "mapping/policy/comp_test_clock",
                  "Test-only: action = [time, obs0]");

class RecordingPredictor : public Predictor {
 public:
  void update(const Transition& t) override { transitions.push_back(t); }
  void finalize() override { ++finalized; }
  std::vector<Transition> transitions;
  int finalized = 0;
};
GRL_REGISTER_TYPE(RecordingPredictor, "predictor/comp_test_recorder",
                  "Test-only: records transitions");

Observation obs(double x) {
  Observation o;
  o.v = Vector::Constant(1, x);
  return o;
}

Vector vec2(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}

TEST(TdAgent, PassesEachTransitionWithTheNextActionToThePredictor) {
  auto tree = testing::build(
      "agent:\n  type: agent/td\n  policy: {type: mapping/policy/comp_test_clock}\n"
      "  predictor: {type: predictor/comp_test_recorder}\n");
  auto* agent = tree->get<Agent>("agent");
  auto* rec = tree->get<RecordingPredictor>("agent/predictor");
  ASSERT_NE(agent, nullptr);
  ASSERT_NE(rec, nullptr);
  Action a;
  agent->start(obs(10), &a);
  EXPECT_EQ(rec->finalized, 1);  // traces are cleared at every episode start
  EXPECT_EQ(a.v, vec2(0, 10));   // the policy sees time 0
  EXPECT_TRUE(rec->transitions.empty());
  agent->step(0.5, obs(11), -1.0, &a);
  EXPECT_EQ(a.v, vec2(0.5, 11));
  agent->step(1.0, obs(12), -2.0, &a);  // a timeout state still gets a step (and a bootstrap)
  EXPECT_EQ(a.v, vec2(1.5, 12));
  ASSERT_EQ(rec->transitions.size(), 2u);
  const Transition& t0 = rec->transitions[0];
  EXPECT_EQ(t0.prev_obs, Vector::Constant(1, 10));
  EXPECT_EQ(t0.prev_action, vec2(0, 10));
  EXPECT_DOUBLE_EQ(t0.tau, 0.5);
  EXPECT_DOUBLE_EQ(t0.reward, -1.0);
  EXPECT_EQ(t0.obs, Vector::Constant(1, 11));
  EXPECT_EQ(t0.action, vec2(0.5, 11));
  EXPECT_FALSE(t0.terminal);
  // The policy's read of the next action's value goes along (Transition::ValueRead).
  EXPECT_EQ(t0.next_read.version, 7u);
  EXPECT_EQ(t0.next_read.projector, tree->get<Policy>("agent/policy"));
  EXPECT_DOUBLE_EQ(t0.next_read.value, 0.5);
  const Transition& t1 = rec->transitions[1];
  EXPECT_EQ(t1.prev_obs, Vector::Constant(1, 11));
  EXPECT_EQ(t1.prev_action, vec2(0.5, 11));
  EXPECT_EQ(t1.obs, Vector::Constant(1, 12));
  EXPECT_EQ(t1.action, vec2(1.5, 12));
  EXPECT_DOUBLE_EQ(t1.next_read.value, 1.5);
  // An absorbing end: a terminal transition, no action sampled.
  agent->end(1.0, obs(13), 5.0);
  ASSERT_EQ(rec->transitions.size(), 3u);
  const Transition& t2 = rec->transitions[2];
  EXPECT_TRUE(t2.terminal);
  EXPECT_EQ(t2.next_read.version, 0u);  // no next action, so no read of its value
  EXPECT_EQ(t2.prev_obs, Vector::Constant(1, 12));
  EXPECT_EQ(t2.prev_action, vec2(1.5, 12));
  EXPECT_EQ(t2.obs, Vector::Constant(1, 13));
  EXPECT_DOUBLE_EQ(t2.reward, 5.0);
  // The next episode starts from time 0 again.
  agent->start(obs(20), &a);
  EXPECT_EQ(rec->finalized, 2);
  EXPECT_EQ(a.v, vec2(0, 20));
  agent->step(1.0, obs(21), 0.0, &a);
  EXPECT_EQ(rec->transitions.back().prev_obs, Vector::Constant(1, 20));
  EXPECT_EQ(a.v, vec2(1, 21));
}

TEST(FixedAgent, ActsWithThePolicyAndItsClock) {
  auto tree = testing::build(
      "agent: {type: agent/fixed, policy: {type: mapping/policy/comp_test_clock}}\n");
  auto* agent = tree->get<Agent>("agent");
  Action a;
  agent->start(obs(1), &a);
  EXPECT_EQ(a.v, vec2(0, 1));
  agent->step(0.25, obs(2), 0, &a);
  agent->step(0.25, obs(3), 0, &a);
  EXPECT_EQ(a.v, vec2(0.5, 3));
  agent->end(0.25, obs(4), 0);
  agent->start(obs(5), &a);
  EXPECT_EQ(a.v, vec2(0, 5));
}

TEST(TdAgent, RequiresAPolicyAndAPredictor) {
  const std::string e = testing::build_error(
      "agent: {type: agent/td, policy: {type: mapping/policy/comp_test_clock}}\n");
  EXPECT_NE(e.find("predictor"), std::string::npos) << e;
}

}  // namespace
}  // namespace grl
