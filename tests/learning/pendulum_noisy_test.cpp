// Learning test: cfg/pendulum/sarsa_tc_noisy.yaml, the reference experiment behind
// environment/pre/noise, still learns the swing-up, and its exporter/csv logs every transition
// of the greedy test episodes.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "learning/env_sample_util.h"
#include "support/test_util.h"

namespace grl {
namespace {

// The rows of a transition log with a "line" header (comma separated).
std::vector<std::vector<double>> read_csv(const std::string& file, std::string* header) {
  std::istringstream in(testing::read_file(file));
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

class PendulumNoisyLearning : public ::testing::TestWithParam<int> {};

TEST_P(PendulumNoisyLearning, LearnsTheSwingUpUnderNoiseAndLogsTheTestTransitions) {
  const int seed = GetParam();
  const std::string dir = testing::temp_dir("noisy-seed" + std::to_string(seed));
  const Vector curve = testing::run_sample(
      "cfg/pendulum/sarsa_tc_noisy.yaml", static_cast<uint64_t>(seed),
      {{"experiment/trials", "330"},
       {"experiment/environment/environment/exporter/file", dir + "/transitions"}});
  ASSERT_EQ(curve.size(), 30);
  ASSERT_TRUE(curve.allFinite());
  // Seeds 0-2: the first three tests average -4657, -3801 and -4338 (the pendulum hardly comes
  // up); the best of the last ten is -923, -868 and -852.
  EXPECT_LT(curve.head(3).mean(), -3000) << curve.transpose();
  EXPECT_GT(curve.tail(10).maxCoeff(), -1000) << curve.transpose();

  // The log: one row per test-episode start and step (30 episodes of 100 steps).
  std::string header;
  const auto rows = read_csv(dir + "/transitions-test-0.csv", &header);
  EXPECT_EQ(header, "time[0], state[0], state[1], state[2], observation[0], observation[1], action[0], "
                    "reward[0], terminal[0]");
  ASSERT_EQ(rows.size(), 30u * 101u);
  double episode_return = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    ASSERT_EQ(r.size(), 9u) << "row " << i;
    for (double v : r) ASSERT_TRUE(std::isfinite(v)) << "row " << i;
    // The model's own observation (before the sensor noise): the angle from the bottom, wrapped.
    // Compared around the circle: both columns are rounded to 6 decimals, which can put one of
    // them on the other side of the wrap.
    EXPECT_LT(std::fabs(std::remainder(r[4] - (r[1] + M_PI), 2 * M_PI)), 2e-6) << "row " << i;
    EXPECT_GE(r[4], 0);
    EXPECT_LE(r[4], 2 * M_PI);
    EXPECT_EQ(r[2], r[5]) << "row " << i;  // the angular velocity, unchanged
    if (i % 101 == 0) {
      EXPECT_EQ(r[0], 0.0) << "row " << i;  // an episode start
      episode_return = 0;
    } else {
      episode_return += r[7];
    }
    // The test episode's return is the sum of its logged rewards (printed with 6 decimals).
    if (i % 101 == 100) {
      EXPECT_NEAR(episode_return, curve[static_cast<Eigen::Index>(i / 101)], 1e-3);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, PendulumNoisyLearning, ::testing::Values(0, 1, 2));

}  // namespace
}  // namespace grl
