// solver/vi with predictor/full/vi and predictor/full/qi on a deterministic chain through a test
// observation model (values computed by hand), and solver/agent's simulated episodes.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/agents/agent.h"
#include "grl/observation_models/observation_model.h"
#include "grl/predictors/full.h"
#include "grl/solvers/solver.h"
#include "predictors/chain_mdp.h"
#include "solvers/model_test_util.h"

namespace grl::testing {
namespace {

// States 0, 1, 2 on a line; action 1 moves right, action 0 stays. Entering state 2 is absorbing
// with reward 1; every other step costs nothing.
class ChainModel : public ObservationModel {
 public:
  double step(const Observation& obs, const Vector& action, Observation* next, double* reward, int* terminal) override {
    ++calls;
    const double s = obs.v[0];
    next->v = vec({action[0] > 0.5 ? std::min(s + 1, 2.0) : s});
    *terminal = next->v[0] == 2 ? 2 : 0;
    *reward = *terminal == 2 ? 1 : 0;
    return 1;
  }
  int calls = 0;
};

TEST(ValueIteration, FullViSweepsReachTheDiscountedValues) {
  auto tree = build(chain_yaml() + rep("v") + "states: {type: discretizer/uniform, min: [0], max: [1], steps: [2]}\n");
  ChainModel model;
  auto vi = build_by_hand<FullPredictor>("predictor/full/vi", {{"gamma", 0.9}, {"model", &model},
                                                               {"discretizer", tree->find("actions")},
                                                               {"projector", tree->find("state")},
                                                               {"representation", tree->find("v")}});
  auto solver = build_by_hand<Solver>("solver/vi", {{"sweeps", int64_t(1)}, {"discretizer", tree->find("states")},
                                                    {"predictor", vi.get()}});
  Observation none;
  solver->solve(none);  // state 0 first (sees V(1) = 0), then V(1) = 1
  Projection p;
  auto value = [&](double s) {
    tree->get<Projector>("state")->project(vec({s}), &p);
    return tree->get<Representation>("v")->value(p);
  };
  EXPECT_NEAR(value(1), 1, 1e-12);
  EXPECT_NEAR(value(0), 0, 1e-12);
  solver->solve(none);
  EXPECT_NEAR(value(0), 0.9, 1e-12);
  EXPECT_EQ(model.calls, 8);  // 2 sweeps x 2 states x 2 actions
}

TEST(ValueIteration, FullQiBacksUpEveryAction) {
  auto tree = build(chain_yaml() + rep("q"));
  ChainModel model;
  auto qi = build_by_hand<FullPredictor>("predictor/full/qi", {{"gamma", 0.9}, {"model", &model},
                                                               {"discretizer", tree->find("actions")},
                                                               {"projector", tree->find("pair")},
                                                               {"representation", tree->find("q")}});
  auto q = [&](double s, double a) {
    Projection p;
    tree->get<Projector>("pair")->project(vec({s, a}), &p);
    return tree->get<Representation>("q")->value(p);
  };
  for (int i = 0; i < 20; ++i) {
    qi->backup(vec({1}));
    qi->backup(vec({0}));
  }
  EXPECT_NEAR(q(1, 1), 1, 1e-12);
  EXPECT_NEAR(q(1, 0), 0.9, 1e-12);
  EXPECT_NEAR(q(0, 1), 0.9, 1e-12);
  EXPECT_NEAR(q(0, 0), 0.81, 1e-12);
  // update() backs up at the transition's first observation.
  Transition t = transition(0, {0}, 0, 0, {0});
  EXPECT_NO_THROW(qi->update(t));
}

// Counts the calls a solver makes; always moves right.
class CountingAgent : public Agent {
 public:
  void start(const Observation& obs, Action* action) override {
    ++starts;
    action->v = vec({1});
  }
  void step(double tau, const Observation& obs, double reward, Action* action) override {
    ++steps;
    action->v = vec({1});
  }
  void end(double tau, const Observation& obs, double reward) override { ++ends; }
  int starts = 0, steps = 0, ends = 0;
};

TEST(AgentSolver, RunsStepsInEpisodesFromTheStart) {
  ChainModel model;
  CountingAgent agent;
  auto solver = build_by_hand<Solver>("solver/agent", {{"steps", int64_t(10)}, {"horizon", int64_t(5)},
                                                       {"start", vec({0})}, {"model", &model}, {"agent", &agent}});
  Observation none;
  solver->solve(none);
  // Each episode from 0: a step to 1, then the absorbing step to 2: 5 episodes of 2 steps.
  EXPECT_EQ(model.calls, 10);
  EXPECT_EQ(agent.starts, 5);
  EXPECT_EQ(agent.ends, 5);
  EXPECT_EQ(agent.steps, 5);
}

}  // namespace
}  // namespace grl::testing
