// cfg/flyer2d/sarsa.yaml: learning this task takes longer than the test budget, so the sample is
// built and run for a few episodes (learning and greedy test episodes) and must give finite returns
// in the task's reward range.
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

TEST(LearningFlyer2d, SampleConfigurationRuns) {
  const Vector curve = run_sample("cfg/flyer2d/sarsa.yaml", 0, {{"experiment/trials", "22"}});
  ASSERT_EQ(curve.size(), 2);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_LE(curve.maxCoeff(), 0);
}

}  // namespace
}  // namespace grl::testing
