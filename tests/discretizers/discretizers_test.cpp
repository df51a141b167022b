// discretizer/peaked, discretizer/policy and discretizer/split.
#include <gtest/gtest.h>

#include "grl/discretizers/discretizer.h"
#include "policies/fakes.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::vec;

std::vector<double> first_dim(const std::vector<Vector>& points) {
  std::vector<double> out;
  for (const Vector& p : points) out.push_back(p[0]);
  return out;
}

TEST(PeakedDiscretizer, PointsAreDenserAtTheCenter) {
  auto tree = testing::build(R"(
peaked:
  type: discretizer/peaked
  min: [-1]
  max: [3]
  steps: [5]
  peaking: [2]
uniform:
  type: discretizer/peaked
  min: [-1]
  max: [3]
  steps: [5]
)");
  auto* d = tree->get<Discretizer>("peaked");
  // center 1, half range 2, f(x) = x (1/2 + |x|/2): f(+-0.5) = +-0.375.
  const std::vector<double> expected = {-1, 1 - 0.75, 1, 1 + 0.75, 3};
  const auto got = first_dim(d->options(Vector()));
  ASSERT_EQ(got.size(), 5u);
  for (size_t k = 0; k < 5; ++k) EXPECT_NEAR(got[k], expected[k], 1e-12) << k;
  EXPECT_EQ(d->discretize(vec({0.6})), 1u);  // nearer 0.25 than 1
  EXPECT_EQ(d->discretize(vec({0.7})), 2u);
  EXPECT_EQ(first_dim(tree->get<Discretizer>("uniform")->options(Vector())), (std::vector<double>{-1, 0, 1, 2, 3}));
}

TEST(PeakedDiscretizer, EnumeratesTheFirstDimensionFastest) {
  auto tree = testing::build(R"(
d:
  type: discretizer/peaked
  min: [0, 10]
  max: [1, 20]
  steps: [2, 3]
  peaking: [1, 4]
)");
  auto* d = tree->get<Discretizer>("d");
  const auto& p = d->options(Vector());
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0], vec({0, 10}));
  EXPECT_EQ(p[1], vec({1, 10}));
  EXPECT_EQ(p[2], vec({0, 15}));
  EXPECT_EQ(p[5], vec({1, 20}));
  EXPECT_EQ(d->discretize(vec({0.9, 14})), 3u);
}

TEST(PolicyDiscretizer, OffersThePolicysActionAtThePoint) {
  auto tree = testing::build(R"(
policy:
  type: mapping/policy/parameterized/state_feedback
  operating_state: [0]
  operating_action: [1]
  gains: [2]
d:
  type: discretizer/policy
  policy: policy
)");
  auto* d = tree->get<Discretizer>("d");
  EXPECT_EQ(d->size(), 1u);
  const auto& p = d->options(vec({0.5}));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], vec({1 + 2 * -0.5}));
  EXPECT_EQ(d->options(vec({-1}))[0], vec({3}));
}

std::string split(int identify) {
  return R"(
a:
  type: discretizer/uniform
  min: [0]
  max: [1]
  steps: [2]
b:
  type: discretizer/uniform
  min: [5]
  max: [7]
  steps: [3]
d:
  type: discretizer/split
  identify: )" + std::to_string(identify) + R"(
  discretizer1: a
  discretizer2: b
)";
}

TEST(SplitDiscretizer, ConcatenatesAndIdentifiesTheParts) {
  auto before = testing::build(split(-1));
  const auto& p = before->get<Discretizer>("d")->options(Vector());
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0], vec({0, 0}));
  EXPECT_EQ(p[1], vec({0, 1}));
  EXPECT_EQ(p[2], vec({1, 5}));
  EXPECT_EQ(p[4], vec({1, 7}));
  EXPECT_EQ(before->get<Discretizer>("d")->discretize(vec({1, 6.2})), 3u);
  EXPECT_EQ(before->get<Discretizer>("d")->discretize(vec({0, 6.2})), 1u);  // part 1, nearest to 6.2

  auto after = testing::build(split(1));
  EXPECT_EQ(after->get<Discretizer>("d")->options(Vector())[3], vec({6, 1}));
  EXPECT_EQ(after->get<Discretizer>("d")->discretize(vec({5.1, 1})), 2u);

  auto plain = testing::build(split(0));
  auto* d = plain->get<Discretizer>("d");
  EXPECT_EQ(d->size(), 5u);
  EXPECT_EQ(first_dim(d->options(Vector())), (std::vector<double>{0, 1, 5, 6, 7}));
  EXPECT_EQ(d->discretize(vec({0.2})), 0u);
  EXPECT_EQ(d->discretize(vec({3.5})), 2u);  // 5 is nearer than 1
  EXPECT_EQ(d->discretize(vec({2.9})), 1u);
}

}  // namespace
}  // namespace grl
