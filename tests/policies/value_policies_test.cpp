// mapping/policy/value/v, mapping/policy/action_probability and the non-policy mappings
// (represented, value, timeline, displacement) with hand-built models and representations.
#include <cmath>
#include <gtest/gtest.h>

#include "grl/policies/policy.h"
#include "policies/fakes.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::vec;

std::unique_ptr<ConfigTree> discretizer_and_sampler() {
  return testing::build(R"(
discretizer:
  type: discretizer/uniform
  min: [-1]
  max: [1]
  steps: [3]
sampler:
  type: sampler/greedy
)");
}

TEST(VPolicy, OneStepLookaheadThroughTheModel) {
  auto tree = discretizer_and_sampler();
  testing::IdentityProjector projector;
  testing::FunctionRepresentation v([](const Vector& s) { return s[0]; });
  testing::ShiftModel model;
  Configuration c;
  c.set("gamma", 0.5);
  c.set("discretizer", tree->find("discretizer"));
  c.set("model", static_cast<Configurable*>(&model));
  c.set("projector", static_cast<Configurable*>(&projector));
  c.set("representation", static_cast<Configurable*>(&v));
  c.set("sampler", tree->find("sampler"));
  auto policy = testing::make<ValuePolicy>("mapping/policy/value/v", c);
  Observation obs;
  obs.v = vec({0});
  Vector values;
  policy->values(obs, &values);
  // value(a) = -|a| + 0.5 V(s + a)
  EXPECT_EQ(values, vec({-1 + 0.5 * -1, 0, -1 + 0.5 * 1}));
  Action a;
  policy->act(0, obs, &a);
  EXPECT_EQ(a.v, vec({0}));
  // Next to the absorbing region the value is just the reward.
  obs.v = vec({9.5});
  policy->values(obs, &values);
  EXPECT_EQ(values, vec({-1 + 0.5 * 8.5, 0.5 * 9.5, -1}));
  EXPECT_DOUBLE_EQ(policy->value(obs), 0.5 * 9.5);  // greedy expected value
  model.fail = true;
  policy->values(obs, &values);
  EXPECT_EQ(values, vec({0, 0, 0}));
}

TEST(ActionProbabilityPolicy, DrawsActionsWithSoftmaxProbabilitiesOfThePreferences) {
  auto tree = testing::build(R"(
discretizer:
  type: discretizer/uniform
  min: [0]
  max: [3]
  steps: [4]
)");
  testing::IdentityProjector projector;
  testing::FunctionRepresentation p([](const Vector& sa) {
    const double a = sa[1];
    return a == 0 ? 1.0 : a == 1 ? 3.0 : a == 2 ? 0.0 : -1.0;
  });
  Configuration c;
  c.set("discretizer", tree->find("discretizer"));
  c.set("projector", static_cast<Configurable*>(&projector));
  c.set("representation", static_cast<Configurable*>(&p));
  auto policy = testing::make<Policy>("mapping/policy/action_probability", c, "test", 21);
  Observation obs;
  obs.v = vec({0.5});
  Action a;
  std::vector<int> counts(4, 0);
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    policy->act(k, obs, &a);
    counts[static_cast<size_t>(a.v[0])]++;
  }
  // Preferences 1, 3, 0, -1: P(k) = exp(p_k) / (e + e^3 + 1 + 1/e).
  const double z = std::exp(1.0) + std::exp(3.0) + 1.0 + std::exp(-1.0);
  const double expected[4] = {std::exp(1.0) / z, std::exp(3.0) / z, 1.0 / z, std::exp(-1.0) / z};
  for (size_t k = 0; k < 4; ++k) {
    const double se = std::sqrt(expected[k] * (1 - expected[k]) / n);
    EXPECT_NEAR(counts[k] / double(n), expected[k], 4 * se) << "action " << k;
  }
}

TEST(Mappings, RepresentedReadsTheRepresentationThroughTheProjector) {
  testing::IdentityProjector projector;
  testing::FunctionRepresentation r([](const Vector& x) { return 2 * x[0] + x[1]; }, 2);
  Configuration c;
  c.set("projector", static_cast<Configurable*>(&projector));
  c.set("representation", static_cast<Configurable*>(&r));
  auto m = testing::make<Mapping>("mapping/represented", c);
  Vector y;
  EXPECT_DOUBLE_EQ(m->read(vec({1, 3}), &y), 5);
  EXPECT_EQ(y, vec({5, 5}));
}

TEST(Mappings, ValueIsTheGreedyPoliciesMaximum) {
  auto tree = discretizer_and_sampler();
  testing::IdentityProjector projector;
  testing::FunctionRepresentation q([](const Vector& sa) { return -(sa[1] - sa[0]) * (sa[1] - sa[0]); });
  Configuration c;
  c.set("discretizer", tree->find("discretizer"));
  c.set("projector", static_cast<Configurable*>(&projector));
  c.set("representation", static_cast<Configurable*>(&q));
  c.set("sampler", tree->find("sampler"));
  auto policy = testing::make<ValuePolicy>("mapping/policy/value/q", c);
  Configuration mc;
  mc.set("policy", static_cast<Configurable*>(policy.get()));
  auto m = testing::make<Mapping>("mapping/value", mc);
  Vector y;
  EXPECT_DOUBLE_EQ(m->read(vec({0.4}), &y), -0.16);  // best action 0: -(0 - 0.4)^2
  EXPECT_DOUBLE_EQ(m->read(vec({0.9}), &y), -0.01);  // best action 1
}

TEST(Mappings, TimelineHoldsTheLastRowAtOrBeforeTheTime) {
  testing::TableImporter importer({vec({0, 10, 100}), vec({1, 11, 101}), vec({2.5, 12, 102})});
  Configuration c;
  c.set("importer", static_cast<Configurable*>(&importer));
  auto m = testing::make<Mapping>("mapping/timeline", c);
  Vector y;
  EXPECT_EQ((m->read(vec({-1}), &y), y), vec({10, 100}));
  EXPECT_EQ((m->read(vec({0}), &y), y), vec({10, 100}));
  EXPECT_EQ((m->read(vec({0.99}), &y), y), vec({10, 100}));
  EXPECT_EQ((m->read(vec({1}), &y), y), vec({11, 101}));
  EXPECT_EQ((m->read(vec({2.4}), &y), y), vec({11, 101}));
  EXPECT_EQ((m->read(vec({7}), &y), y), vec({12, 102}));
}

TEST(Mappings, DisplacementIsThePredictedChangeUnderThePolicy) {
  auto tree = testing::build(R"(
policy:
  type: mapping/policy/parameterized/state_feedback
  operating_state: [1, 0]
  operating_action: [0]
  gains: [0.5, 0]
)");
  testing::ShiftModel model;
  Configuration c;
  c.set("policy", tree->find("policy"));
  c.set("model", static_cast<Configurable*>(&model));
  auto m = testing::make<Mapping>("mapping/displacement", c);
  Vector y;
  m->read(vec({3, 7}), &y);  // action 0.5 (1 - 3) = -1 moves the first element by -1
  EXPECT_EQ(y, vec({-1, 0}));
  model.fail = true;
  m->read(vec({3, 7}), &y);
  EXPECT_EQ(y, vec({0, 0}));
}

}  // namespace
}  // namespace grl
