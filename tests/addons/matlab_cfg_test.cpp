// cfg/matlab/pendulum_swingup.yaml and cfg/matlab/sarsa.yaml, used by the MEX functions (manual
// 9), also work together from C++: the split configuration drives the same loop as grl_test.m.
#include <gtest/gtest.h>

#include "grl/agents/agent.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

TEST(MatlabConfigurations, SplitEnvironmentAndAgentFilesRunEpisodes) {
  ConfigTree env_tree, agent_tree;
  env_tree.load_file(source_path("cfg/matlab/pendulum_swingup.yaml"));
  env_tree.instantiate();
  agent_tree.load_file(source_path("cfg/matlab/sarsa.yaml"));
  agent_tree.instantiate();
  Environment* env = env_tree.get<Environment>("environment");
  Agent* agent = agent_tree.get<Agent>("agent");
  ASSERT_NE(env, nullptr);
  ASSERT_NE(agent, nullptr);
  // The MEX spec comes from the task's provided values.
  ASSERT_NE(env_tree.value("environment/task/observation_dims"), nullptr);
  EXPECT_EQ(std::get<int64_t>(*env_tree.value("environment/task/observation_dims")), 2);
  EXPECT_EQ(std::get<int64_t>(*env_tree.value("environment/task/action_dims")), 1);
  for (int episode = 0; episode < 3; ++episode) {
    Observation obs;
    Action action;
    env->start(0, &obs);
    agent->start(obs, &action);
    int terminal = 0, steps = 0;
    while (terminal == 0) {
      ASSERT_EQ(action.size(), 1);
      ASSERT_TRUE(action[0] == -3 || action[0] == 0 || action[0] == 3) << action[0];
      double reward;
      const double tau = env->step(action.v, &obs, &reward, &terminal);
      ++steps;
      if (terminal == 2) {
        agent->end(tau, obs, reward);
      } else {
        agent->step(tau, obs, reward, &action);
      }
    }
    EXPECT_EQ(steps, 100);
  }
}

}  // namespace
}  // namespace grl::testing
