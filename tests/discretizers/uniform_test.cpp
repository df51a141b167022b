// discretizer/uniform (algorithm facts B.6).
#include <gtest/gtest.h>

#include "grl/discretizers/discretizer.h"
#include "support/test_util.h"

namespace grl {
namespace {

Vector vec(std::initializer_list<double> values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double d : values) v[i++] = d;
  return v;
}

std::unique_ptr<ConfigTree> discretizer(const std::string& params) {
  return testing::build("d:\n  type: discretizer/uniform\n" + params);
}

std::string discretizer_error(const std::string& params) {
  return testing::build_error("d:\n  type: discretizer/uniform\n" + params);
}

TEST(UniformDiscretizer, EvenlySpacedPointsWithTheFirstDimensionFastest) {
  auto tree = discretizer("  min: [-1, 0]\n  max: [1, 10]\n  steps: [3, 2]\n");
  auto* d = tree->get<Discretizer>("d");
  ASSERT_NE(d, nullptr);
  const std::vector<Vector> expected = {vec({-1, 0}),  vec({0, 0}),  vec({1, 0}),
                                        vec({-1, 10}), vec({0, 10}), vec({1, 10})};
  EXPECT_EQ(d->size(), 6u);
  EXPECT_EQ(d->options(vec({0, 0})), expected);
}

TEST(UniformDiscretizer, PendulumVoltages) {
  auto tree = discretizer("  min: [-3]\n  max: [3]\n  steps: [3]\n");
  auto* d = tree->get<Discretizer>("d");
  EXPECT_EQ(d->options(vec({0})), (std::vector<Vector>{vec({-3}), vec({0}), vec({3})}));
  auto five = discretizer("  min: [0]\n  max: [1]\n  steps: [5]\n");
  EXPECT_EQ(five->get<Discretizer>("d")->options(vec({0}))[3], vec({0.75}));
}

TEST(UniformDiscretizer, OneStepIsJustTheMinimum) {
  auto tree = discretizer("  min: [2, -1]\n  max: [4, 1]\n  steps: [1, 3]\n");
  auto* d = tree->get<Discretizer>("d");
  EXPECT_EQ(d->options(vec({0, 0})), (std::vector<Vector>{vec({2, -1}), vec({2, 0}), vec({2, 1})}));
}

TEST(UniformDiscretizer, DiscretizePicksTheNearestPointFirstOnTies) {
  auto tree = discretizer("  min: [-1, 0]\n  max: [1, 10]\n  steps: [3, 2]\n");
  auto* d = tree->get<Discretizer>("d");
  EXPECT_EQ(d->discretize(vec({-0.9, 1})), 0u);
  EXPECT_EQ(d->discretize(vec({0.2, 9})), 4u);   // (0, 10)
  EXPECT_EQ(d->discretize(vec({5, -5})), 2u);    // outside: clamps to the nearest, (1, 0)
  EXPECT_EQ(d->discretize(vec({0.5, 6})), 4u);   // tie 0 / 1 on the first dimension: 0
  EXPECT_EQ(d->discretize(vec({-0.5, 5})), 0u);  // ties on both: (-1, 0)
  // Every point maps to itself.
  const auto& points = d->options(vec({0, 0}));
  for (size_t k = 0; k < points.size(); ++k) EXPECT_EQ(d->discretize(points[k]), k);
}

TEST(UniformDiscretizer, DefaultsToTheTaskActionRange) {
  auto tree = testing::build(
      "task: {type: task/pendulum/swingup}\n"
      "d: {type: discretizer/uniform, steps: [5]}\n");
  EXPECT_EQ(tree->get<Discretizer>("d")->options(vec({0})),
            (std::vector<Vector>{vec({-3}), vec({-1.5}), vec({0}), vec({1.5}), vec({3})}));
}

TEST(UniformDiscretizer, BadStepsAreConfigurationErrors) {
  std::string e = discretizer_error("  min: [0, 0]\n  max: [1, 1]\n  steps: [3]\n");
  EXPECT_NE(e.find("steps"), std::string::npos) << e;
  e = discretizer_error("  min: [0]\n  max: [1]\n  steps: [2.5]\n");
  EXPECT_NE(e.find("positive integers"), std::string::npos) << e;
  e = discretizer_error("  min: [0]\n  max: [1]\n  steps: [0]\n");
  EXPECT_NE(e.find("steps"), std::string::npos) << e;
  e = discretizer_error("  min: [0, 1]\n  max: [1]\n  steps: [2, 2]\n");
  EXPECT_NE(e.find("max"), std::string::npos) << e;
}

}  // namespace
}  // namespace grl
