// agent/filtering and agent/sub/filtering: index mapping with padding both ways; agent/delayed_td.
#include <gtest/gtest.h>

#include "agents/agent_fakes.h"
#include "grl/agents/agent.h"
#include "policies/fakes.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::vec;

TEST(FilteringAgent, MapsObservationAndActionIndicesWithPadding) {
  testing::RecordingAgent inner(vec({7, 8}));
  Configuration c;
  c.set("observation_idx", vec({2, -1, 0}));
  c.set("action_idx", vec({1, -1, 0, 1}));
  c.set("action_dims", int64_t{2});
  c.set("agent", static_cast<Configurable*>(&inner));
  auto f = testing::make<Agent>("agent/filtering", c);
  Observation o;
  o.v = vec({10, 11, 12});
  Action a;
  f->start(o, &a);
  EXPECT_EQ(inner.calls[0].obs, vec({12, 0, 10}));
  EXPECT_EQ(a.v, vec({8, 0, 7, 8}));
  o.v = vec({20, 21, 22});
  f->step(0.5, o, 3, &a);
  EXPECT_EQ(inner.calls[1].obs, vec({22, 0, 20}));
  EXPECT_DOUBLE_EQ(inner.calls[1].tau, 0.5);
  EXPECT_DOUBLE_EQ(inner.calls[1].reward, 3);
  f->end(1, o, 4);
  EXPECT_EQ(inner.calls[2].what, "end");
  EXPECT_EQ(inner.calls[2].obs, vec({22, 0, 20}));
}

TEST(FilteringAgent, EmptyIndicesPassVectorsUnchangedAndBadIndicesAreErrors) {
  testing::RecordingAgent inner(vec({7, 8}));
  Configuration c;
  c.set("agent", static_cast<Configurable*>(&inner));
  auto f = testing::make<Agent>("agent/filtering", c);
  Observation o;
  o.v = vec({1, 2});
  Action a;
  f->start(o, &a);
  EXPECT_EQ(inner.calls[0].obs, vec({1, 2}));
  EXPECT_EQ(a.v, vec({7, 8}));
  c.set("action_idx", vec({2}));
  c.set("action_dims", int64_t{2});
  EXPECT_THROW(testing::make<Agent>("agent/filtering", c), ConfigError);
  c.set("action_idx", vec({0.5}));
  c.set("action_dims", int64_t{0});
  EXPECT_THROW(testing::make<Agent>("agent/filtering", c), ConfigError);
}

TEST(FilteringSubAgent, ConfidenceIsJudgedOnTheFilteredObservation) {
  auto tree = testing::build(R"(
sub:
  type: agent/sub/filtering
  observation_idx: [1]
  agent:
    type: agent/sub/compartmentalized
    min: [0]
    max: [1]
    agent:
      type: agent/fixed
      policy: {type: mapping/policy/parameterized/pid, setpoint: [0], p: [1]}
)");
  auto* sub = tree->get<SubAgent>("sub");
  Observation o;
  o.v = vec({5, 0.5});
  EXPECT_EQ(sub->confidence(o), 1);
  o.v = vec({0.5, 5});
  EXPECT_EQ(sub->confidence(o), 0);
  Action a;
  sub->start(o, &a);
  EXPECT_EQ(a.v, vec({-5}));  // the PID saw only element 1
}

TEST(DelayedTdAgent, PolicyAndPredictorSeeThePreviousActionWhenDelayed) {
  testing::EchoPolicy policy(1);
  testing::RecordingPredictor predictor;
  Configuration c;
  c.set("policy", static_cast<Configurable*>(&policy));
  c.set("predictor", static_cast<Configurable*>(&predictor));
  c.set("control_delay", 0.5);
  c.set("action_dims", int64_t{1});
  auto agent = testing::make<Agent>("agent/delayed_td", c);
  Observation o;
  o.v = vec({1, 2});
  Action a;
  agent->start(o, &a);  // sees [1, 2, 0] and acts 2
  EXPECT_EQ(policy.inputs[0], vec({1, 2, 0}));
  EXPECT_EQ(a.v, vec({2}));
  EXPECT_EQ(predictor.finalized, 1);
  o.v = vec({3, 4});
  agent->step(1, o, -1, &a);  // sees [3, 4, 2] and acts 4
  EXPECT_EQ(policy.inputs[1], vec({3, 4, 2}));
  ASSERT_EQ(predictor.transitions.size(), 1u);
  const Transition& t = predictor.transitions[0];
  EXPECT_EQ(t.prev_obs, vec({1, 2, 0}));
  EXPECT_EQ(t.prev_action, vec({2}));
  EXPECT_EQ(t.obs, vec({3, 4, 2}));
  EXPECT_EQ(t.action, vec({4}));
  EXPECT_DOUBLE_EQ(t.reward, -1);
  agent->end(1, o, 5);
  ASSERT_EQ(predictor.transitions.size(), 2u);
  EXPECT_TRUE(predictor.transitions[1].terminal);
  EXPECT_EQ(predictor.transitions[1].prev_obs, vec({3, 4, 2}));
  EXPECT_EQ(predictor.transitions[1].obs, vec({3, 4, 4}));
}

TEST(DelayedTdAgent, WithoutDelayItIsPlainTd) {
  testing::EchoPolicy policy(1);
  testing::RecordingPredictor predictor;
  Configuration c;
  c.set("policy", static_cast<Configurable*>(&policy));
  c.set("predictor", static_cast<Configurable*>(&predictor));
  auto agent = testing::make<Agent>("agent/delayed_td", c);
  Observation o;
  o.v = vec({1, 2});
  Action a;
  agent->start(o, &a);
  agent->step(1, o, 0, &a);
  EXPECT_EQ(policy.inputs[0], vec({1, 2}));
  EXPECT_EQ(predictor.transitions[0].prev_obs, vec({1, 2}));
  EXPECT_EQ(predictor.transitions[0].obs, vec({1, 2}));
}

}  // namespace
}  // namespace grl
