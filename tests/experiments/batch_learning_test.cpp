// experiment/batch_learning mechanics with hand-built model, task, predictor and test agent.
#include <gtest/gtest.h>

#include "agents/agent_fakes.h"
#include "grl/environments/environment.h"
#include "grl/experiments/experiment.h"
#include "policies/fakes.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::vec;

// State [x, t]; observation [x]; next x = x + action; reward -x'; absorbing beyond 10, timeout
// after 0.25 (0.1 per step).
class LineModel : public Model {
 public:
  double step(const Vector& state, const Vector& actuation, Vector* next) override {
    *next = state;
    (*next)[0] += actuation[0];
    (*next)[1] += 0.1;
    return 0.1;
  }
};

class LineTask : public Task {
 public:
  bool invertible = true;
  void start(int test, Vector* state) override {
    starts.push_back(test);
    *state = vec({0, 0});
  }
  void observe(const Vector& state, Observation* obs, int* terminal) const override {
    obs->v = state.head(1);
    *terminal = state[0] > 10 ? 2 : state[1] > 0.25 ? 1 : 0;
  }
  void evaluate(const Vector& state, const Vector& action, const Vector& next, double* reward) const override {
    *reward = -next[0];
  }
  bool invert(const Observation& obs, Vector* state, double time) const override {
    if (!invertible) return false;
    *state = vec({obs.v[0], time});
    return true;
  }
  std::vector<int> starts;
};

struct Fixture {
  LineModel model;
  LineTask task;
  testing::RecordingPredictor predictor;
  testing::RecordingAgent agent{vec({1})};
  std::unique_ptr<Experiment> experiment;

  explicit Fixture(const std::string& output = "") {
    Configuration c;
    c.set("batches", int64_t{2});
    c.set("batch_size", int64_t{500});
    c.set("output", output);
    c.set("model", static_cast<Configurable*>(&model));
    c.set("task", static_cast<Configurable*>(&task));
    c.set("predictor", static_cast<Configurable*>(&predictor));
    c.set("test_agent", static_cast<Configurable*>(&agent));
    c.set("observation_min", vec({9}));
    c.set("observation_max", vec({11}));
    c.set("action_min", vec({-0.5}));
    c.set("action_max", vec({1.5}));
    experiment = testing::make<Experiment>("experiment/batch_learning", c, "experiment", 5);
  }
};

TEST(BatchLearning, LearnsFromRandomModelTransitionsThenTestsOncePerBatch) {
  const std::string dir = testing::temp_dir("batch_mechanics");
  Fixture f(dir + "/out");
  const Vector curve = f.experiment->run();
  ASSERT_EQ(f.predictor.transitions.size(), 1000u);
  EXPECT_EQ(f.predictor.finalized, 2);
  int absorbing = 0;
  double mean_action = 0;
  for (const Transition& t : f.predictor.transitions) {
    ASSERT_GE(t.prev_obs[0], 9);
    ASSERT_LT(t.prev_obs[0], 11);
    ASSERT_GE(t.prev_action[0], -0.5);
    ASSERT_LT(t.prev_action[0], 1.5);
    mean_action += t.prev_action[0] / 1000;
    EXPECT_DOUBLE_EQ(t.obs[0], t.prev_obs[0] + t.prev_action[0]);  // one model step
    EXPECT_DOUBLE_EQ(t.reward, -t.obs[0]);                         // evaluated on (state, action, next)
    EXPECT_EQ(t.terminal, t.obs[0] > 10);
    EXPECT_DOUBLE_EQ(t.tau, 1);  // discrete time
    if (!t.terminal) {
      ASSERT_EQ(t.action.size(), 1);
      ASSERT_GE(t.action[0], -0.5);
      ASSERT_LT(t.action[0], 1.5);
    }
    absorbing += t.terminal;
  }
  EXPECT_NEAR(mean_action, 0.5, 0.1);
  EXPECT_GT(absorbing, 300);  // P(x + a > 10) = 0.625
  EXPECT_LT(absorbing, 950);
  // Test episodes: start(1), then the constant agent moves 1 per step until the timeout (3 steps).
  EXPECT_EQ(f.task.starts, (std::vector<int>{1, 1}));
  ASSERT_EQ(curve.size(), 2);
  EXPECT_DOUBLE_EQ(curve[0], -(1 + 2 + 3));
  EXPECT_EQ(f.agent.calls.size(), 8u);  // (start + 3 steps) x 2
  const std::string text = testing::read_file(dir + "/out-0.txt");
  EXPECT_NE(text.find("              0             500          -6.000           3.000"), std::string::npos) << text;
  EXPECT_NE(text.find("              1            1000          -6.000           3.000"), std::string::npos) << text;
}

TEST(BatchLearning, DrawsActionsFromTheDiscretizerWhenGiven) {
  auto tree = testing::build("d:\n  type: discretizer/uniform\n  min: [-1]\n  max: [1]\n  steps: [3]\n");
  LineModel model;
  LineTask task;
  testing::RecordingPredictor predictor;
  testing::RecordingAgent agent{vec({0})};
  Configuration c;
  c.set("batches", int64_t{1});
  c.set("batch_size", int64_t{3000});
  c.set("model", static_cast<Configurable*>(&model));
  c.set("task", static_cast<Configurable*>(&task));
  c.set("predictor", static_cast<Configurable*>(&predictor));
  c.set("test_agent", static_cast<Configurable*>(&agent));
  c.set("observation_min", vec({0}));
  c.set("observation_max", vec({1}));
  c.set("action_min", vec({-1}));
  c.set("action_max", vec({1}));
  c.set("discretizer", tree->find("d"));
  testing::make<Experiment>("experiment/batch_learning", c)->run();
  std::vector<int> counts(3, 0);
  for (const Transition& t : predictor.transitions) {
    ASSERT_EQ(t.prev_action[0], std::round(t.prev_action[0]));
    counts[static_cast<size_t>(t.prev_action[0] + 1)]++;
  }
  for (int n : counts) EXPECT_NEAR(n / 3000.0, 1 / 3.0, 0.04);
}

TEST(BatchLearning, ATaskThatCannotInvertIsAnError) {
  Fixture f;
  f.task.invertible = false;
  try {
    f.experiment->run();
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("Task does not support inversion"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace grl
