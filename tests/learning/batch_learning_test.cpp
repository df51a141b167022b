// cfg/pendulum/batch_q_tc.yaml: the pendulum swing-up learned from random transitions alone.
#include <gtest/gtest.h>

#include "grl/core/tree.h"
#include "grl/experiments/experiment.h"
#include "support/test_util.h"

namespace grl {
namespace {

TEST(BatchLearningPendulum, SwingsUpFromRandomTransitions) {
  const std::string dir = testing::temp_dir("batch_pendulum");
  for (uint64_t seed : {1, 2}) {
    ConfigTree::Options options;
    options.seed = seed;
    options.seed_given = true;
    ConfigTree tree(options);
    tree.load_file(testing::source_path("cfg/pendulum/batch_q_tc.yaml"));
    tree.override_value("experiment/output", dir + "/batch");
    tree.instantiate();
    const Vector curve = tree.get<Experiment>("experiment")->run();
    ASSERT_EQ(curve.size(), 30);
    // Hanging still scores -4935 and spinning at full voltage -3508; a swing-up about -1100.
    EXPECT_GT(curve[29], -1300) << "seed " << seed;
    EXPECT_GT(curve.tail(10).minCoeff(), -1500) << "seed " << seed;
  }
}

}  // namespace
}  // namespace grl
