// Random-policy soak: 1,000 episodes per task, with uniformly random actions in the task's
// action range, stay finite and inside each task's documented bounds (docs/environments.md).
#include <cmath>

#include "environments/env_test_util.h"
#include "grl/core/rng.h"

namespace grl::testing {
namespace {

struct Soak {
  const char* name;
  std::string yaml;
  int max_steps;  // per episode (episodes end earlier on termination)
  // Allowed excess over the provided observation bounds, per observation element (empty = none);
  // see docs/environments.md for why some observations may exceed their nominal range.
  std::vector<double> slack;
};

std::string dyn(const std::string& dynamics, const std::string& task, double step = 0.05,
                int sub = 5, const std::string& extra = "") {
  return modeled(dynamical(dynamics, step, sub) + extra, "    type: " + task + "\n");
}

const char* kMap = "map:\n  type: mapping/puddle\n  seed: 3\n  smoothing: 0.08\n  steepness: 2\n";

std::vector<Soak> soaks() {
  const double inf = kInf;
  return {
      {"pendulum/swingup", dyn("dynamics/pendulum", "task/pendulum/swingup", 0.03), 100, {}},
      {"pendulum/regulator",
       dyn("dynamics/pendulum", "task/pendulum/regulator", 0.03),
       101,
       {inf, 0}},
      {"cart_pole/swingup",
       dyn("dynamics/cart_pole", "task/cart_pole/swingup"),
       200,
       {0.5, 0, 0, 0}},
      {"cart_pole/balancing",
       dyn("dynamics/cart_pole", "task/cart_pole/balancing"),
       200,
       {0.5, 0.3, inf, inf}},
      {"cart_pole/regulator",
       dyn("dynamics/cart_pole", "task/cart_pole/regulator"),
       200,
       {0.5, inf, inf, inf}},
      {"cart_double_pole/balancing",
       dyn("dynamics/cart_double_pole", "task/cart_double_pole/balancing"),
       200,
       {0.5, 0.5, 0.5, inf, inf, inf}},
      {"cart_double_pole/swingup",
       dyn("dynamics/cart_double_pole", "task/cart_double_pole/swingup"),
       100,
       {0.5, 0, 0, 0, inf, inf}},
      {"cart_double_pole/regulator",
       dyn("dynamics/cart_double_pole", "task/cart_double_pole/regulator"),
       100,
       {0.5, inf, inf, inf, inf, inf}},
      {"acrobot/balancing",
       dyn("dynamics/acrobot", "task/acrobot/balancing"),
       100,
       {0.1, 0.1, inf, inf}},
      {"acrobot/regulator",
       dyn("dynamics/acrobot", "task/acrobot/regulator"),
       100,
       {0, 0, 0.5, 0.5}},
      {"mountain/regulator",
       std::string(kMap) + modeled(dynamical("dynamics/mountain") + "      map: map\n",
                                   "    type: task/mountain/regulator\n    stddev: [0, 0, 0, 0]\n"),
       100,
       {0.3, 0.3, inf, inf}},
      {"puddle/regulator",
       std::string(kMap) +
           modeled("    type: model/puddle\n    map: map\n",
                   "    type: task/puddle/regulator\n    map: map\n    stddev: [0, 0, 0, 0]\n"),
       100,
       {0.05, 0.05, inf, inf}},
      {"windy/movement",
       modeled("    type: model/windy\n", "    type: task/windy/movement\n"),
       100,
       {}},
      {"pinball/movement",
       modeled("    type: model/pinball\n", "    type: task/pinball/movement\n"),
       100,
       {0.02, 0.02, inf, inf}},
      {"pinball/regulator",
       modeled("    type: model/pinball\n", "    type: task/pinball/regulator\n"),
       100,
       {0.02, 0.02, inf, inf}},
      {"compass_walker/walk",
       modeled("    type: model/compass_walker\n", "    type: task/compass_walker/walk\n"),
       50,
       {0.2, 0.4, 0, 0, 0.5, 0, 0}},
      {"compass_walker/vref",
       modeled("    type: model/compass_walker\n", "    type: task/compass_walker/vref\n"),
       50,
       {0.5, 1.5, inf, inf, 0.5}},
      {"compass_walker/vrefu",
       modeled("    type: model/compass_walker\n", "    type: task/compass_walker/vrefu\n"),
       50,
       {0.5, 1.5, inf, inf, 0.5}},
      {"flyer2d/regulator",
       dyn("dynamics/flyer2d", "task/flyer2d/regulator"),
       60,
       {0.1, 0.1, 0, inf, inf, inf}},
      {"swimmer/reaching",
       "environment:\n  type: environment/modeled\n  model:\n    type: model/dynamical\n    "
       "dynamics:\n"
       "      type: dynamics/swimmer\n      segments: 3\n  task:\n    type: task/swimmer/reaching\n"
       "    segments: 3\n    randomization: 0.1\n",
       20,
       {0, 0, 0, 0, 0, 0, inf, inf, inf}},
      {"tlm/balancing", dyn("dynamics/tlm", "task/tlm/balancing"), 61, {0, 0, 0.5, 0.5}},
      {"tlm/regulator", dyn("dynamics/tlm", "task/tlm/regulator"), 50, {0, 0, 0.5, 0.5}},
      {"tlm/reaching", dyn("dynamics/tlm", "task/tlm/reaching"), 50, {0, 0, 0.5, 0.5, 0, 0}},
  };
}

TEST(RandomPolicySoak, ThousandEpisodesPerTaskStayFiniteAndInBounds) {
  for (const Soak& soak : soaks()) {
    SCOPED_TRACE(soak.name);
    auto tree = build(soak.yaml, 42);
    auto* env = tree->get<Environment>("environment");
    ASSERT_NE(env, nullptr);
    const Vector omin = provided(*tree, "environment/task/observation_min");
    const Vector omax = provided(*tree, "environment/task/observation_max");
    const Vector amin = provided(*tree, "environment/task/action_min");
    const Vector amax = provided(*tree, "environment/task/action_max");
    const Eigen::Index n = omin.size();
    Vector slack = Vector::Zero(n);
    for (size_t i = 0; i < soak.slack.size() && i < size_t(n); ++i)
      slack[Eigen::Index(i)] = soak.slack[i];
    Rng rng(7);
    Vector action(amin.size());
    Vector worst = Vector::Zero(n);
    long steps = 0;
    bool finite = true;
    for (int episode = 0; episode < 1000; ++episode) {
      Observation obs;
      env->start(episode % 10 == 9 ? 1 : 0, &obs);
      int terminal = kContinue;
      for (int k = 0; k < soak.max_steps && terminal == kContinue; ++k) {
        for (Eigen::Index i = 0; i < action.size(); ++i) action[i] = rng.uniform(amin[i], amax[i]);
        double reward = 0;
        env->step(action, &obs, &reward, &terminal);
        ++steps;
        finite = finite && obs.v.allFinite() && std::isfinite(reward);
        ASSERT_EQ(obs.v.size(), n);
        for (Eigen::Index i = 0; i < n; ++i) {
          worst[i] = std::max(worst[i], std::max(omin[i] - obs.v[i], obs.v[i] - omax[i]));
        }
      }
    }
    EXPECT_TRUE(finite);
    EXPECT_GT(steps, 1000);
    for (Eigen::Index i = 0; i < n; ++i) {
      EXPECT_LE(worst[i], slack[i])
          << "observation element " << i << " exceeds its bounds by " << worst[i];
    }
  }
}

}  // namespace
}  // namespace grl::testing
