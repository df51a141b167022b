// Hot paths allocate nothing: after a warm-up call, acting, sampling and stepping through the
// components of this area make no heap allocation (counted by tests/support/alloc_counter.h;
// unavailable under sanitizers, where the tests skip).
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>

#include "agents/agent_fakes.h"
#include "grl/agents/agent.h"
#include "grl/policies/policy.h"
#include "grl/samplers/sampler.h"
#include "policies/fakes.h"
#include "support/alloc_counter.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::vec;

// Allocations made by `f` called `n` times after one warm-up call; -1 if counting is unavailable
// (sanitizer builds).
long allocations(const std::function<void()>& f, int n = 100) {
  if (!testing::allocation_counting_available()) return -1;
  f();
  testing::start_counting_allocations();
  for (int k = 0; k < n; ++k) f();
  return static_cast<long>(testing::stop_counting_allocations());
}

#define EXPECT_NO_ALLOCATION(expr)                                    \
  do {                                                                \
    const long count_ = allocations([&] { expr; });                   \
    if (count_ < 0) GTEST_SKIP() << "allocation counting unavailable"; \
    EXPECT_EQ(count_, 0) << #expr;                                    \
  } while (0)

TEST(HotPaths, SamplersDoNotAllocate) {
  auto tree = testing::build(R"(
d: {type: discretizer/uniform, min: [-2], max: [2], steps: [9]}
s1: {type: signal/vector}
s2: {type: signal/vector}
greedy: {type: sampler/greedy}
epsilon: {type: sampler/epsilon_greedy, epsilon: [0.3]}
softmax: {type: sampler/softmax}
ou: {type: sampler/ornstein_ohlenbeck, discretizer: d, pub_sub_ou_state: s1}
eou: {type: sampler/epsilon_ornstein_ohlenbeck, discretizer: d, epsilon: 0.5}
acou: {type: sampler/ac_ornstein_ohlenbeck, discretizer: d, epsilon: 0.5, pub_sub_ou_state: s2}
pada: {type: sampler/pada, discretizer: d, delta: [0.5], epsilon: [0.3]}
epada: {type: sampler/epsilon_pada, discretizer: d, delta: [0.5]}
padaou: {type: sampler/pada_ornstein_ohlenbeck, discretizer: d, pada: pada}
)");
  Vector values = vec({0, 1, 2, 3, 4, 3, 2, 1, 0});
  ActionType type;
  double t = 1;
  for (const char* name : {"greedy", "epsilon", "softmax", "ou", "eou", "acou", "pada", "epada", "padaou"}) {
    SCOPED_TRACE(name);
    auto* s = tree->get<Sampler>(name);
    s->sample(0, values, &type);
    EXPECT_NO_ALLOCATION(s->sample(t++, values, &type));
  }
}

TEST(HotPaths, PoliciesDoNotAllocate) {
  auto tree = testing::build(R"(
pid: {type: mapping/policy/parameterized/pid, setpoint: [0, 0, 0, 0], outputs: 1, p: [1, 2, 3, 4], i: [1, 1, 1, 1], il: [1, 1, 1, 1], action_min: [-1], action_max: [1]}
sf: {type: mapping/policy/parameterized/state_feedback, operating_state: [0, 0, 0, 0], operating_action: [0], gains: [1, 2, 3, 4], output_min: [-1], output_max: [1]}
noise: {type: mapping/policy/post/noise, sigma: [0.1], theta: [0.5], output_min: [-1], output_max: [1], policy: sf}
q:
  type: mapping/policy/value/q
  discretizer: {type: discretizer/uniform, min: [-1], max: [1], steps: [5]}
  projector: {type: projector/tile_coding, tilings: 16, memory: 65536, resolution: [1, 1, 1, 1, 1]}
  representation: {type: representation/parameterized/linear, memory: 65536}
  sampler: {type: sampler/epsilon_greedy}
bounded:
  type: mapping/policy/value/q/bounded
  bound: [0.5]
  discretizer: q/discretizer
  projector: q/projector
  representation: q/representation
  sampler: q/sampler
ucb:
  type: mapping/policy/value/q/ucb
  discretizer: q/discretizer
  projector: q/projector
  representation: q/representation
  visit_representation: {type: representation/parameterized/linear, memory: 65536, init_min: [0], init_max: [0]}
probability:
  type: mapping/policy/action_probability
  discretizer: q/discretizer
  projector: q/projector
  representation: q/representation
action:
  type: mapping/policy/action
  sigma: [0.1]
  output_min: [-1]
  output_max: [1]
  projector: {type: projector/tile_coding, tilings: 16, memory: 65536, resolution: [1, 1, 1, 1]}
  representation: {type: representation/parameterized/linear, memory: 65536}
)");
  Observation obs;
  obs.v = vec({0.1, -0.2, 0.3, 0.05});
  Action a;
  double t = 1;
  for (const char* name : {"pid", "sf", "noise", "q", "bounded", "ucb", "probability", "action"}) {
    SCOPED_TRACE(name);
    auto* p = tree->get<Policy>(name);
    p->act(0, obs, &a);
    EXPECT_NO_ALLOCATION(p->act(t++, obs, &a));
  }
}

TEST(HotPaths, ValuePolicyThroughAModelDoesNotAllocate) {
  auto tree = testing::build(R"(
d: {type: discretizer/uniform, min: [-1], max: [1], steps: [3]}
s: {type: sampler/greedy}
)");
  testing::IdentityProjector projector;
  testing::FunctionRepresentation v([](const Vector& x) { return x[0]; });
  testing::ShiftModel model;
  Configuration c;
  c.set("discretizer", tree->find("d"));
  c.set("model", static_cast<Configurable*>(&model));
  c.set("projector", static_cast<Configurable*>(&projector));
  c.set("representation", static_cast<Configurable*>(&v));
  c.set("sampler", tree->find("s"));
  auto policy = testing::make<Policy>("mapping/policy/value/v", c);
  Observation obs;
  obs.v = vec({0.5, 1});
  Action a;
  EXPECT_NO_ALLOCATION(policy->act(1, obs, &a));
}

TEST(HotPaths, AgentsDoNotAllocate) {
  auto tree = testing::build(R"(
left:
  type: agent/sub/compartmentalized
  min: [-10, -10]
  max: [0, 10]
  agent: {type: agent/fixed, policy: {type: mapping/policy/parameterized/pid, setpoint: [0, 0], p: [1, 1]}}
right:
  type: agent/sub/compartmentalized
  min: [0, -10]
  max: [10, 10]
  agent: {type: agent/fixed, policy: {type: mapping/policy/parameterized/pid, setpoint: [0, 0], p: [-1, 1]}}
exclusive: {type: agent/master/exclusive, agent1: left, agent2: right}
filtering: {type: agent/filtering, observation_idx: [1, -1, 0], action_idx: [0, -1], agent: {type: agent/fixed, policy: {type: mapping/policy/parameterized/pid, setpoint: [0, 0, 0], p: [1, 1, 1]}}}
random: {type: agent/master/random, agent1: left, agent2: right}
predicated: {type: agent/master/predicated, agent1: left, agent2: right}
delayed:
  type: agent/delayed_td
  control_delay: 0.5
  policy:
    type: mapping/policy/value/q
    discretizer: {type: discretizer/uniform, min: [-1], max: [1], steps: [3]}
    projector: {type: projector/tile_coding, tilings: 16, memory: 65536, resolution: [1, 1, 1, 1]}
    representation: {type: representation/parameterized/linear, memory: 65536}
    sampler: {type: sampler/epsilon_greedy}
  predictor:
    type: predictor/sarsa
    lambda: 0
    projector: ../../policy/projector
    representation: ../../policy/representation
sequential: {type: agent/master/sequential/additive, agent1: left/agent, agent2: {type: agent/fixed, policy: {type: mapping/policy/parameterized/pid, setpoint: [0, 0, 0], p: [1, 1, 1]}}}
)");
  Observation obs;
  obs.v = vec({0.5, 0.2});
  Action a;
  for (const char* name : {"exclusive", "random", "predicated", "filtering", "sequential", "delayed"}) {
    SCOPED_TRACE(name);
    auto* agent = tree->get<Agent>(name);
    agent->start(obs, &a);
    double x = 0.5;
    EXPECT_NO_ALLOCATION((obs.v[0] = (x = -x), agent->step(1, obs, 0.5, &a)));
  }
}

}  // namespace
}  // namespace grl
