// random_generator/ornstein_uhlenbeck and uniform_integer, trigger, converter/state_action_converter.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/misc/converter.h"
#include "grl/misc/random_generator.h"
#include "grl/misc/trigger.h"
#include "policies/fakes.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::vec;

TEST(OrnsteinUhlenbeckGenerator, MeanRevertingWithTheRightVarianceAndCorrelation) {
  auto tree = testing::build(R"(
g:
  type: random_generator/ornstein_uhlenbeck
  center: 2
  theta: 0.25
  sigma: 0.5
)", 3);
  auto* g = tree->get<RandomGenerator>("g");
  const int n = 60000;
  double sum = 0, sq = 0, lag = 0, prev = 2;
  for (int k = 0; k < n; ++k) {
    const double x = g->get();
    sum += x;
    sq += (x - 2) * (x - 2);
    lag += (x - 2) * (prev - 2);
    prev = x;
  }
  const double var = sq / n;
  EXPECT_NEAR(sum / n, 2, 0.03);
  EXPECT_NEAR(var, 0.25 / (1 - 0.75 * 0.75), 0.02);  // sigma^2 / (1 - (1 - theta)^2)
  EXPECT_NEAR(lag / n / var, 0.75, 0.01);
  g->reset(1);
  // After a reset the process restarts at the center: one step has sd sigma.
  double first = 0;
  for (int k = 0; k < 4000; ++k) {
    g->reset(k + 2);
    const double x = g->get() - 2;
    first += x * x;
  }
  EXPECT_NEAR(std::sqrt(first / 4000), 0.5, 0.02);
}

TEST(UniformIntegerGenerator, EachIntegerBelowMaEquallyOften) {
  auto tree = testing::build("g:\n  type: random_generator/uniform_integer\n  ma: 5\n", 4);
  auto* g = tree->get<RandomGenerator>("g");
  std::vector<int> counts(5, 0);
  const int n = 50000;
  for (int k = 0; k < n; ++k) {
    const double x = g->get();
    ASSERT_EQ(x, std::floor(x));
    ASSERT_GE(x, 0);
    ASSERT_LT(x, 5);
    counts[static_cast<size_t>(x)]++;
  }
  for (int c : counts) EXPECT_NEAR(c / double(n), 0.2, 4 * std::sqrt(0.16 / n));
}

TEST(Trigger, FiresAfterStayingInsideForTheDelay) {
  auto tree = testing::build(R"(
t:
  type: trigger
  min: [-1, -1]
  max: [1, 1]
  delay: 0.3
)");
  auto* t = tree->get<Trigger>("t");
  EXPECT_FALSE(t->check(0.0, vec({0, 0})));
  EXPECT_FALSE(t->check(0.2, vec({0.5, 0})));
  EXPECT_TRUE(t->check(0.3, vec({0.5, 1})));   // inside since 0, 0.3 >= delay (bounds inclusive)
  EXPECT_FALSE(t->check(0.4, vec({1.5, 0})));  // left the box
  EXPECT_FALSE(t->check(0.5, vec({0, 0})));    // inside again since 0.5
  EXPECT_FALSE(t->check(0.7, vec({0, 0})));
  EXPECT_TRUE(t->check(0.8, vec({0, 0})));
  EXPECT_FALSE(t->check(0.1, vec({0, 0})));    // time went back: a new episode restarts the count
  EXPECT_TRUE(t->check(0.4, vec({0, 0})));
}

TEST(StateActionConverter, ReordersStatesAndPadsActions) {
  auto tree = testing::build(R"(
c:
  type: converter/state_action_converter
  state_in: "x, y, z, vx"
  state_out: "z, x"
  action_in: "left, right"
  action_out: "right, knee, left"
)");
  auto* c = tree->get<Converter>("c");
  Vector out;
  c->convert_state(vec({1, 2, 3, 4}), &out);
  EXPECT_EQ(out, vec({3, 1}));
  c->convert_action(vec({0.5, -0.5}), &out);
  EXPECT_EQ(out, vec({-0.5, 0, 0.5}));
  EXPECT_THROW(c->convert_state(vec({1, 2}), &out), ConfigError);
}

TEST(StateActionConverter, EmptyListsLeaveVectorsUnchangedAndUnknownStateNamesAreErrors) {
  auto tree = testing::build("c:\n  type: converter/state_action_converter\n");
  Vector out;
  tree->get<Converter>("c")->convert_state(vec({1, 2}), &out);
  EXPECT_EQ(out, vec({1, 2}));
  const std::string e = testing::build_error(R"(
c:
  type: converter/state_action_converter
  state_in: "x, y"
  state_out: "y, xx"
)");
  EXPECT_NE(e.find("'xx' is not in 'state_in'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'x'"), std::string::npos) << e;
}

}  // namespace
}  // namespace grl
