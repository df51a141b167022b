// environment/modeled and model/dynamical (environment facts 0.2, 0.3) with test-only dynamics
// and task whose numbers are easy to follow by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "grl/environments/environment.h"
#include "grl/signals/signal.h"
#include "support/test_util.h"

namespace grl {
namespace {

// x' = u, t' = 1: RK4 is exact, so one control step moves x by u * control_step.
class RampDynamics : public Dynamics {
 public:
  void eval(const Vector& x, const Vector& u, Vector* xd) const override {
    (*xd)[0] = u[0];
    (*xd)[1] = 1.0;
  }
};
GRL_REGISTER_TYPE(RampDynamics, "dynamics/comp_test_ramp", "Test-only: x' = u");

// State [x, t]. Observation [x]; absorbing when x >= absorb_at; timeout when t > timeout.
// The actuation is half the action. The reward encodes (previous x, action, next x) in
// separate decimal places: 10000 x + 100 a + x'.
class ProbeTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("start", "Start x", 1));
    config->push_back(CRP::Double("absorb_at", "Absorbing threshold on x", 1e9));
    config->push_back(CRP::Double("timeout", "Episode timeout", 100));
    Task::request(role, config);
  }
  void configure(Configuration& config) override {
    start_ = config.get<double>("start");
    absorb_at_ = config.get<double>("absorb_at");
    timeout_ = config.get<double>("timeout");
    provide(config, Vector::Constant(1, -100), Vector::Constant(1, 100), Vector::Constant(1, -10),
            Vector::Constant(1, 10), -1e9, 1e9);
  }
  void start(int test, Vector* state) override {
    state->resize(2);
    (*state)[0] = start_ + 1000 * test;
    (*state)[1] = 0;
  }
  void observe(const Vector& state, Observation* obs, int* terminal) const override {
    obs->v = state.head(1);
    obs->absorbing = state[0] >= absorb_at_;
    *terminal = obs->absorbing ? kAbsorbing : state[1] > timeout_ ? kTimeout : kContinue;
  }
  void evaluate(const Vector& state, const Vector& action, const Vector& next,
                double* reward) const override {
    *reward = 10000 * state[0] + 100 * action[0] + next[0];
  }
  bool actuate(const Vector& prev, const Vector& state, const Vector& action,
               Vector* actuation) const override {
    *actuation = action / 2;
    return true;
  }

 private:
  double start_ = 1, absorb_at_ = 1e9, timeout_ = 100;
};
GRL_REGISTER_TYPE(ProbeTask, "task/comp_test_probe",
                  "Test-only task recording its arguments in the reward");

std::string modeled_yaml(const std::string& env_extra, const std::string& task_extra = "") {
  return "environment:\n"
         "  type: environment/modeled\n" +
         env_extra +
         "  model:\n"
         "    type: model/dynamical\n"
         "    control_step: 0.5\n"
         "    integration_steps: 5\n"
         "    dynamics: {type: dynamics/comp_test_ramp}\n"
         "  task:\n"
         "    type: task/comp_test_probe\n" +
         task_extra;
}

Vector one(double x) { return Vector::Constant(1, x); }

TEST(ModeledEnvironment, RewardUsesPreviousStateActionAndNextState) {
  auto tree = testing::build(modeled_yaml(""));
  auto* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  ASSERT_EQ(obs.v.size(), 1);
  EXPECT_DOUBLE_EQ(obs.v[0], 1.0);
  double reward;
  int terminal;
  // Action 4 -> actuation 2 -> x moves by 2 * 0.5 = 1.
  env->step(one(4), &obs, &reward, &terminal);
  EXPECT_NEAR(obs.v[0], 2.0, 1e-12);
  EXPECT_NEAR(reward, 10000 * 1 + 100 * 4 + 2, 1e-9);
  env->step(one(-2), &obs, &reward, &terminal);
  EXPECT_NEAR(obs.v[0], 1.5, 1e-12);
  EXPECT_NEAR(reward, 10000 * 2 + 100 * -2 + 1.5, 1e-9);
  EXPECT_EQ(terminal, kContinue);
}

TEST(ModeledEnvironment, DiscreteTimeReturnsOneElseTheControlStep) {
  for (int discrete : {1, 0}) {
    auto tree = testing::build(modeled_yaml("  discrete_time: " + std::to_string(discrete) + "\n"));
    auto* env = tree->get<Environment>("environment");
    Observation obs;
    env->start(0, &obs);
    double reward;
    int terminal;
    const double tau = env->step(one(1), &obs, &reward, &terminal);
    EXPECT_DOUBLE_EQ(tau, discrete ? 1.0 : 0.5);
    // Either way the model advanced by one control step.
    EXPECT_NEAR(obs.v[0], 1.25, 1e-12);
  }
  // The default is discrete time.
  auto tree = testing::build(modeled_yaml(""));
  EXPECT_EQ(tree->find("environment")->configuration().get<int64_t>("discrete_time"), 1);
}

TEST(ModeledEnvironment, StateSignalCarriesTheModelStateWithTime) {
  auto tree = testing::build(modeled_yaml(""));
  auto* env = tree->get<Environment>("environment");
  auto* signal = dynamic_cast<VectorSignal*>(
      std::get<Configurable*>(*tree->find("environment")->configuration().find("state")));
  ASSERT_NE(signal, nullptr);
  Observation obs;
  env->start(0, &obs);
  Vector s = signal->get();
  ASSERT_EQ(s.size(), 2);
  EXPECT_DOUBLE_EQ(s[0], 1.0);
  EXPECT_DOUBLE_EQ(s[1], 0.0);
  double reward;
  int terminal;
  env->step(one(2), &obs, &reward, &terminal);
  env->step(one(2), &obs, &reward, &terminal);
  s = signal->get();
  EXPECT_NEAR(s[0], 2.0, 1e-12);
  EXPECT_NEAR(s[1], 1.0, 1e-12);  // two control steps of 0.5 s
}

TEST(ModeledEnvironment, TerminalCodes) {
  // Absorbing: terminal 2 and obs.absorbing.
  {
    auto tree = testing::build(modeled_yaml("", "    absorb_at: 2.5\n"));
    auto* env = tree->get<Environment>("environment");
    Observation obs;
    env->start(0, &obs);
    double reward;
    int terminal;
    env->step(one(4), &obs, &reward, &terminal);  // x = 2
    EXPECT_EQ(terminal, kContinue);
    EXPECT_FALSE(obs.absorbing);
    env->step(one(4), &obs, &reward, &terminal);  // x = 3
    EXPECT_EQ(terminal, kAbsorbing);
    EXPECT_TRUE(obs.absorbing);
  }
  // Timeout: terminal 1, not absorbing; strict t > timeout.
  {
    auto tree = testing::build(modeled_yaml("", "    timeout: 1.0\n"));
    auto* env = tree->get<Environment>("environment");
    Observation obs;
    env->start(0, &obs);
    double reward;
    int terminal = kContinue, steps = 0;
    while (terminal == kContinue && steps < 100) {
      env->step(one(0), &obs, &reward, &terminal);
      ++steps;
    }
    EXPECT_EQ(steps, 3);  // t = 0.5, 1.0, 1.5 > 1.0
    EXPECT_EQ(terminal, kTimeout);
    EXPECT_FALSE(obs.absorbing);
  }
}

std::vector<double> report_columns(const Environment& env) {
  std::ostringstream os;
  env.report(os);
  std::istringstream is(os.str());
  std::vector<double> out;
  for (double d; is >> d;) out.push_back(d);
  return out;
}

TEST(ModeledEnvironment, ReportGivesLearningTimeAndJerk) {
  auto tree = testing::build(modeled_yaml("  discrete_time: 1\n"));
  auto* env = tree->get<Environment>("environment");
  Observation obs;
  double reward;
  int terminal;
  env->start(0, &obs);
  // Actuations (half the actions) 1, 1, -1: jerk = |1 - 0| 0.5 + 0 + |-1 - 1| 0.5 = 1.5.
  for (double a : {2.0, 2.0, -2.0}) env->step(one(a), &obs, &reward, &terminal);
  std::ostringstream os;
  env->report(os);
  EXPECT_EQ(os.str(), "           1.500           1.500");  // two columns of width 15
  // A test episode adds no learning time; its own jerk is reported.
  env->start(1, &obs);
  env->step(one(6), &obs, &reward, &terminal);
  auto cols = report_columns(*env);
  ASSERT_EQ(cols.size(), 2u);
  EXPECT_DOUBLE_EQ(cols[0], 1.5);
  EXPECT_DOUBLE_EQ(cols[1], 1.5);  // |3 - 0| 0.5
  // Learning time accumulates over learning episodes (in simulated seconds, even with
  // discrete time) until a reset.
  env->start(0, &obs);
  env->step(one(0), &obs, &reward, &terminal);
  EXPECT_DOUBLE_EQ(report_columns(*env)[0], 2.0);
  env->reset(1);
  EXPECT_DOUBLE_EQ(report_columns(*env)[0], 0.0);
}

TEST(ModeledEnvironment, StartPassesTheTestIndexToTheTask) {
  auto tree = testing::build(modeled_yaml(""));
  auto* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(2, &obs);
  EXPECT_DOUBLE_EQ(obs.v[0], 2001.0);
  env->start(0, &obs);
  EXPECT_DOUBLE_EQ(obs.v[0], 1.0);
}

TEST(DynamicalModel, SubstepsOfControlStepOverIntegrationSteps) {
  // With x' = u the result is exact for any number of substeps, and time advances by the
  // control step.
  for (int steps : {1, 3, 10}) {
    auto tree =
        testing::build("m:\n  type: model/dynamical\n  control_step: 0.2\n  integration_steps: " +
                       std::to_string(steps) + "\n  dynamics: {type: dynamics/comp_test_ramp}\n");
    auto* model = tree->get<Model>("m");
    Vector x(2), next;
    x << 1.0, 4.0;
    EXPECT_DOUBLE_EQ(model->step(x, one(3), &next), 0.2);
    EXPECT_NEAR(next[0], 1.6, 1e-12);
    EXPECT_NEAR(next[1], 4.2, 1e-12);
  }
  EXPECT_NE(testing::build_error("m:\n  type: model/dynamical\n  control_step: 0\n"
                                 "  dynamics: {type: dynamics/comp_test_ramp}\n"),
            "");
}

}  // namespace
}  // namespace grl
