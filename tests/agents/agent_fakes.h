// Recording stand-ins for agents, policies and predictors in agent tests.
#pragma once

#include <string>
#include <vector>

#include "grl/agents/agent.h"
#include "grl/policies/policy.h"
#include "grl/predictors/predictor.h"

namespace grl::testing {

// An agent that records its calls and answers with a fixed action.
class RecordingAgent : public Agent {
 public:
  struct Call {
    std::string what;  // start, step, end
    double tau = 0, reward = 0;
    Vector obs;
  };
  explicit RecordingAgent(Vector action) : action_(std::move(action)) {}
  void start(const Observation& obs, Action* action) override {
    calls.push_back({"start", 0, 0, obs.v});
    action->v = action_;
  }
  void step(double tau, const Observation& obs, double reward, Action* action) override {
    calls.push_back({"step", tau, reward, obs.v});
    action->v = action_;
  }
  void end(double tau, const Observation& obs, double reward) override { calls.push_back({"end", tau, reward, obs.v}); }
  std::vector<Call> calls;
  Vector action_;
};

// A policy that records its inputs and answers with its input's first element + 1 per dimension.
class EchoPolicy : public Policy {
 public:
  explicit EchoPolicy(Eigen::Index dims) : dims_(dims) {}
  void act(double time, const Observation& in, Action* out) override {
    inputs.push_back(in.v);
    times.push_back(time);
    out->v = Vector::Constant(dims_, in.v[0] + 1);
  }
  std::vector<Vector> inputs;
  std::vector<double> times;
  Eigen::Index dims_;
};

class RecordingPredictor : public Predictor {
 public:
  void update(const Transition& t) override { transitions.push_back(t); }
  void finalize() override { ++finalized; }
  std::vector<Transition> transitions;
  int finalized = 0;
};

}  // namespace grl::testing
