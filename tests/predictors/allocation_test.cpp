// Predictor updates allocate nothing once their buffers have grown (warm-up): every update
// rule runs a cycle of chain transitions with malloc counted.
//
// Counting interposes malloc/calloc/realloc in the test executable (glibc's __libc_* functions do
// the work), which catches operator new and Eigen's allocations alike. Sanitizer builds intercept
// malloc themselves, so the check is skipped there.
#include <cstddef>

#include "chain_mdp.h"

#include "support/alloc_counter.h"

namespace grl::testing {
namespace {

struct Case {
  const char* name;
  std::string yaml;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<Case> cases() {
  const std::string trace = "{type: trace/enumerated/replacing}";
  const std::string qpolicy =
      "{type: mapping/policy/value/q, discretizer: actions, projector: pair, representation: q, "
      "sampler: {type: sampler/epsilon_greedy, epsilon: [0.1]}}";
  return {
      {"sarsa",
       rep("q") + "predictor: {type: predictor/sarsa, projector: pair, representation: q, trace: " +
           trace + "}\n"},
      {"td", rep("v") +
                 "predictor: {type: predictor/td, projector: state, representation: v, trace: " +
                 trace + "}\n"},
      {"expected_sarsa", rep("q") + "policy: " + qpolicy +
                             "\npredictor: {type: predictor/expected_sarsa, projector: pair, "
                             "representation: q, policy: policy, "
                             "trace: " +
                             trace + "}\n"},
      {"qv", rep("q") + rep("v") +
                 "predictor: {type: predictor/qv, q_projector: pair, q_representation: q, "
                 "v_projector: state, "
                 "v_representation: v, trace: " +
                 trace + "}\n"},
      {"advantage", rep("q") +
                        "predictor: {type: predictor/advantage, kappa: 0.5, discretizer: actions, "
                        "projector: pair, "
                        "representation: q, trace: " +
                        trace + "}\n"},
      {"ggq", rep("q", 2) + "policy: " + qpolicy +
                  "\npredictor: {type: predictor/ggq, projector: pair, representation: q, policy: "
                  "policy}\n"},
      {"ac_action", rep("v") + rep("u") +
                        "predictor: {type: predictor/ac/action, step_limit: [1], critic_projector: "
                        "state, critic_representation: v, "
                        "critic_trace: " +
                        trace + ", actor_projector: state, actor_representation: u, actor_trace: " +
                        trace + "}\n"},
      {"ac_probability",
       rep("v") + rep("q") +
           "predictor: {type: predictor/ac/probability, critic_projector: state, "
           "critic_representation: v, "
           "critic_trace: " +
           trace + ", actor_projector: pair, actor_representation: q, actor_trace: " + trace +
           ", discretizer: actions}\n"},
      {"ac_q", rep("q") + rep("u") +
                   "predictor: {type: predictor/ac/q, kappa: 0.5, update_method: cacla, "
                   "critic_projector: pair, critic_representation: q, "
                   "critic_trace: " +
                   trace + ", actor_projector: state, actor_representation: u}\n"},
      {"ac_qv", rep("q") + rep("v") + rep("u") +
                    "predictor: {type: predictor/ac/qv, critic_q_projector: pair, "
                    "critic_q_representation: q, "
                    "critic_v_projector: state, critic_v_representation: v, critic_v_trace: " +
                    trace + ", actor_projector: state, actor_representation: u}\n"},
      {"dpg", rep("v") + rep("g") + rep("u") +
                  "predictor: {type: predictor/dpg, projector: state, critic_representation: v, "
                  "critic_trace: " +
                  trace + ", advantage_representation: g, actor_representation: u}\n"},
      {"multi",
       rep("v") + rep("q") +
           "predictor: {type: predictor/multi, predictor1: {type: predictor/td, projector: state, "
           "representation: v, "
           "trace: " +
           trace +
           "}, predictor2: {type: predictor/sarsa, projector: pair, representation: q, trace: " +
           trace + "}}\n"},
  };
}

void episode(Predictor& p, const std::vector<Transition>& ts) {
  p.finalize();
  for (const Transition& t : ts) p.update(t);
}

class PredictorAllocation : public ::testing::TestWithParam<Case> {};

TEST_P(PredictorAllocation, UpdatesAllocateNothingAfterWarmUp) {
  if (!allocation_counting_available()) GTEST_SKIP() << "malloc counting is not available in this build";
  Chain c(GetParam().yaml);
  Predictor& p = c.predictor();
  const std::vector<Transition> ts = {
      transition(0, {1}, 1, 1, {0}),     transition(1, {0}, -1, 2, {1}),
      transition(2, {0.4}, 0.5, 1, {1}), transition(1, {1}, 0.2, 0, {0}),
      transition(0, {0}, 1, 1, {1}),     transition(1, {0.7}, 0.3, 2, {0}),
      transition(2, {1}, 2, 2, {}, true)};
  for (int k = 0; k < 3; ++k) episode(p, ts);  // buffers and trace queues reach their sizes
  start_counting_allocations();
  for (int k = 0; k < 3; ++k) episode(p, ts);
  EXPECT_EQ(stop_counting_allocations(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Predictors, PredictorAllocation, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace grl::testing
