// mapping/policy/sample_feedback: the sample at the current time with its feedback gain, clipped;
// mapping/policy/feed_forward: the controls mapping read at the time.
#include <gtest/gtest.h>

#include "grl/policies/sample_feedback.h"
#include "solvers/model_test_util.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

Vector v1(double a) { return Vector::Constant(1, a); }
Vector v2(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}

TEST(SampleFeedback, UsesTheLastSampleAtOrBeforeTheTime) {
  auto policy = build_by_hand<SampleFeedbackPolicy>("mapping/policy/sample_feedback",
                                                    {{"output_min", v1(-2)}, {"output_max", v1(2)}});
  Observation obs;
  obs.v = v2(1, 1);
  Action a;
  policy->act(0, obs, &a);  // no samples yet: random within the limits
  EXPECT_LE(std::abs(a.v[0]), 2);
  Matrix g0(1, 2), g1(1, 2);
  g0 << 1, 0;
  g1 << 0, -1;
  policy->set_samples({0, 1}, {v2(0, 0), v2(1, 0)}, {v1(0.5), v1(-0.5)}, {g0, g1});
  policy->act(0, obs, &a);
  EXPECT_DOUBLE_EQ(a.v[0], 1.5);  // 0.5 + 1 * (1 - 0)
  policy->act(0.7, obs, &a);
  EXPECT_DOUBLE_EQ(a.v[0], 1.5);
  policy->act(1, obs, &a);
  EXPECT_DOUBLE_EQ(a.v[0], -1.5);  // -0.5 - 1 * (1 - 0)
  obs.v = v2(1, 5);
  policy->act(3, obs, &a);
  EXPECT_DOUBLE_EQ(a.v[0], -2) << "clipped";
}

TEST(FeedForward, ReadsTheControlsAtTheTime) {
  auto tree = build(R"(
controls: {type: mapping/multisine, inputs: 1, outputs: 1, sines: 2}
policy: {type: mapping/policy/feed_forward, controls: controls}
)");
  auto* policy = tree->get<Policy>("policy");
  auto* controls = tree->get<Mapping>("controls");
  Observation obs;
  obs.v = v2(3, 4);
  Action a;
  Vector want;
  for (double t : {0.0, 0.3, 2.0}) {
    policy->act(t, obs, &a);
    controls->read(v1(t), &want);
    EXPECT_DOUBLE_EQ(a.v[0], want[0]);
  }
}

}  // namespace
}  // namespace grl::testing
