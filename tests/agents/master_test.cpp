// Master and sub-agents: two compartmentalized sub-agents split the state space and the right one
// acts in each region; the semi-MDP intervals and discounted rewards each one sees; the random
// and predicated choices; the sequential masters.
#include <gtest/gtest.h>

#include <cmath>

#include "agents/agent_fakes.h"
#include "grl/agents/agent.h"
#include "policies/fakes.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::RecordingAgent;
using testing::vec;

Observation at(double x) {
  Observation o;
  o.v = vec({x});
  return o;
}

// Two sub-agents: "left" for x in [-10, 0] acting -1, "right" for x in [0, 10] acting +1.
struct Split {
  RecordingAgent left{vec({-1})}, right{vec({1})};
  std::unique_ptr<SubAgent> left_sub, right_sub;
  std::unique_ptr<Agent> master;

  explicit Split(const std::string& type, double gamma = 0.5) {
    Configuration l, r, m;
    l.set("min", vec({-10}));
    l.set("max", vec({0}));
    l.set("agent", static_cast<Configurable*>(&left));
    r.set("min", vec({0}));
    r.set("max", vec({10}));
    r.set("agent", static_cast<Configurable*>(&right));
    left_sub = testing::make<SubAgent>("agent/sub/compartmentalized", l, "left");
    right_sub = testing::make<SubAgent>("agent/sub/compartmentalized", r, "right");
    m.set("gamma", gamma);
    m.set("agent1", static_cast<Configurable*>(left_sub.get()));
    m.set("agent2", static_cast<Configurable*>(right_sub.get()));
    master = testing::make<Agent>(type, m, "master", 3);
  }
};

TEST(CompartmentalizedSubAgent, ConfidenceIsOneInsideTheBoxOnly) {
  Split s("agent/master/exclusive");
  EXPECT_EQ(s.left_sub->confidence(at(-3)), 1);
  EXPECT_EQ(s.left_sub->confidence(at(0)), 1);
  EXPECT_EQ(s.left_sub->confidence(at(0.1)), 0);
  EXPECT_EQ(s.right_sub->confidence(at(11)), 0);
}

TEST(ExclusiveMaster, TheSubAgentOfEachRegionActsWithSemiMdpIntervals) {
  Split s("agent/master/exclusive", 0.5);
  Action a;
  s.master->start(at(-1), &a);  // left region
  EXPECT_EQ(a.v, vec({-1}));
  s.master->step(1, at(-2), 1, &a);
  EXPECT_EQ(a.v, vec({-1}));
  s.master->step(1, at(2), 2, &a);  // right region: right starts
  EXPECT_EQ(a.v, vec({1}));
  s.master->step(1, at(3), 4, &a);
  EXPECT_EQ(a.v, vec({1}));
  s.master->step(1, at(-4), 8, &a);  // back left
  EXPECT_EQ(a.v, vec({-1}));
  s.master->end(1, at(-5), 16);

  // Left acted at t=0,1 then at t=4: its interval [1, 4) collected 2 + 0.5*4 + 0.25*8 = 6.
  const auto& l = s.left.calls;
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0].what, "start");
  EXPECT_EQ(l[1].what, "step");
  EXPECT_DOUBLE_EQ(l[1].tau, 1);
  EXPECT_DOUBLE_EQ(l[1].reward, 1);
  EXPECT_EQ(l[2].what, "step");
  EXPECT_DOUBLE_EQ(l[2].tau, 3);
  EXPECT_DOUBLE_EQ(l[2].reward, 2 + 0.5 * 4 + 0.25 * 8);
  EXPECT_EQ(l[2].obs, vec({-4}));
  EXPECT_EQ(l[3].what, "end");
  EXPECT_DOUBLE_EQ(l[3].tau, 1);
  EXPECT_DOUBLE_EQ(l[3].reward, 16);
  // Right acted at t=2 and 3; its last interval [3, 5) collected 8 + 0.5*16.
  const auto& r = s.right.calls;
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].what, "start");
  EXPECT_EQ(r[0].obs, vec({2}));
  EXPECT_DOUBLE_EQ(r[1].reward, 4);
  EXPECT_EQ(r[2].what, "end");
  EXPECT_DOUBLE_EQ(r[2].tau, 2);
  EXPECT_DOUBLE_EQ(r[2].reward, 8 + 0.5 * 16);
}

TEST(ExclusiveMaster, BuiltFromYamlTheRightConstantControllerActsInEachRegion) {
  auto tree = testing::build(R"(
master:
  type: agent/master/exclusive
  agent1:
    type: agent/sub/compartmentalized
    min: [0, -100]
    max: [3.14159, 100]
    agent:
      type: agent/fixed
      policy:
        type: mapping/policy/discrete/random
        discretizer: {type: discretizer/uniform, min: [-3], max: [-3], steps: [1]}
  agent2:
    type: agent/sub/compartmentalized
    min: [3.14159, -100]
    max: [6.2832, 100]
    agent:
      type: agent/fixed
      policy:
        type: mapping/policy/discrete/random
        discretizer: {type: discretizer/uniform, min: [3], max: [3], steps: [1]}
)");
  auto* master = tree->get<Agent>("master");
  Action a;
  Observation o;
  o.v = vec({1, 0});
  master->start(o, &a);
  EXPECT_EQ(a.v, vec({-3}));
  for (double x : {0.5, 4.0, 6.0, 2.0, 3.2}) {
    o.v = vec({x, 1});
    master->step(1, o, 0, &a);
    EXPECT_EQ(a.v, vec({x < 3.14159 ? -3.0 : 3.0})) << x;
  }
}

TEST(RandomMaster, ChoosesAmongConfidentSubAgentsOnly) {
  Split s("agent/master/random");
  Action a;
  s.master->start(at(-1), &a);
  for (int k = 0; k < 50; ++k) {
    s.master->step(1, at(k % 2 ? 5.0 : -5.0), 0, &a);
    EXPECT_EQ(a.v[0], k % 2 ? 1 : -1);
  }
  // At 0 both are confident: each about half of the time.
  int left = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    s.master->step(1, at(0), 0, &a);
    left += a.v[0] < 0;
  }
  EXPECT_NEAR(left / double(n), 0.5, 4 * std::sqrt(0.25 / n));
}

TEST(PredicatedMaster, FirstAgentAlwaysRunsAndActsWhereConfident) {
  Split s("agent/master/predicated");
  Action a;
  s.master->start(at(5), &a);  // left not confident at 5: right acts
  EXPECT_EQ(a.v, vec({1}));
  s.master->step(1, at(-5), 1, &a);
  EXPECT_EQ(a.v, vec({-1}));
  s.master->step(1, at(5), 2, &a);
  EXPECT_EQ(a.v, vec({1}));
  EXPECT_EQ(s.left.calls.size(), 3u);  // runs every step
  ASSERT_EQ(s.right.calls.size(), 2u);
  EXPECT_DOUBLE_EQ(s.right.calls[1].tau, 2);  // right's interval spans both steps
  EXPECT_DOUBLE_EQ(s.right.calls[1].reward, 1 + 0.5 * 2);
}

TEST(VoluntarySubAgent, StripsTheConfidenceElementAndReportsIt) {
  RecordingAgent inner(vec({0.5, 0.8, -2}));
  Configuration c;
  c.set("dim", int64_t{1});
  c.set("agent", static_cast<Configurable*>(&inner));
  auto v = testing::make<SubAgent>("agent/sub/voluntary", c);
  EXPECT_EQ(v->confidence(at(0)), 1);
  Action a;
  v->start(at(0), &a);
  EXPECT_EQ(a.v, vec({0.5, -2}));
  EXPECT_DOUBLE_EQ(v->confidence(at(0)), 0.8);
}

TEST(SequentialMaster, SecondAgentSeesTheSuggestionAndGivesTheAction) {
  auto tree = testing::build(R"(
master:
  type: agent/master/sequential
  agent1:
    type: agent/fixed
    policy: {type: mapping/policy/parameterized/state_feedback, operating_state: [0], operating_action: [0], gains: [-2]}
  agent2:
    type: agent/fixed
    policy: {type: mapping/policy/parameterized/state_feedback, operating_state: [0, 0], operating_action: [0.5], gains: [0, -1]}
additive:
  type: agent/master/sequential/additive
  output_min: [-1]
  output_max: [1]
  agent1: master/agent1
  agent2:
    type: agent/fixed
    policy: {type: mapping/policy/parameterized/state_feedback, operating_state: [0, 0], operating_action: [0.25], gains: [0, 0.5]}
)");
  Action a;
  Observation o;
  o.v = vec({0.2});
  // a1 = 2 x = 0.4; agent2 sees [0.2, 0.4] and outputs 0.5 + a1 = 0.9.
  tree->get<Agent>("master")->start(o, &a);
  EXPECT_NEAR(a.v[0], 0.9, 1e-12);
  // additive: a2 = 0.25 - 0.5 a1 = 0.05; executed a1 + a2 = 0.45.
  tree->get<Agent>("additive")->start(o, &a);
  EXPECT_NEAR(a.v[0], 0.45, 1e-12);
  o.v = vec({1});  // a1 = 2, a2 = -0.75: 1.25 clipped to 1
  tree->get<Agent>("additive")->step(1, o, 0, &a);
  EXPECT_DOUBLE_EQ(a.v[0], 1);
}

}  // namespace
}  // namespace grl
