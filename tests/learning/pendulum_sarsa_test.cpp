// Learning test: cfg/pendulum/sarsa_tc.yaml (the reference experiment) run through grld learns
// to swing the pendulum up, and its output is reproducible from the seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "learning/env_sample_util.h"
#include "support/test_util.h"

namespace grl {
namespace {

using Rows = std::vector<std::vector<double>>;

// Runs grld on the reference experiment with 330 episodes (300 learning + 30 test episodes)
// and returns the output rows.
Rows run_sarsa(int seed, const std::string& dir) {
  const std::string command = testing::binary_path("grld") + " -q -s " + std::to_string(seed) +
                              " " + testing::source_path("cfg/pendulum/sarsa_tc.yaml") +
                              " experiment/trials=330 experiment/output=" + dir + "/sarsa";
  std::string output;
  const int status = testing::run_command(command, &output);
  EXPECT_EQ(status, 0) << command << "\n" << output;
  return testing::read_rows(dir + "/sarsa-0.txt");
}

class PendulumSarsaLearning : public ::testing::TestWithParam<int> {};

TEST_P(PendulumSarsaLearning, GreedyReturnBetterThanMinus1100Within300Episodes) {
  const int seed = GetParam();
  const Rows rows = run_sarsa(seed, testing::temp_dir("sarsa-seed" + std::to_string(seed)));
  ASSERT_EQ(rows.size(), 30u);
  double best = -1e300;
  std::vector<double> returns;
  for (size_t i = 0; i < rows.size(); ++i) {
    ASSERT_GE(rows[i].size(), 8u);                               // 6 columns + learn time, jerk
    EXPECT_EQ(rows[i][0], 10.0 * static_cast<double>(i + 1));    // learning episodes so far
    EXPECT_EQ(rows[i][1], 1000.0 * static_cast<double>(i + 1));  // 100 steps each
    EXPECT_EQ(rows[i][3], 100.0);                                // test episode of 100 steps
    if (rows[i][0] <= 300) best = std::max(best, rows[i][2]);
    returns.push_back(rows[i][2]);
  }
  EXPECT_GT(best, -1100.0) << "seed " << seed;
  // It learned: the first greedy policy (after 10 episodes) is far worse, and the later ones
  // are consistently good.
  EXPECT_LT(returns.front(), -2000.0) << "seed " << seed;
  std::vector<double> last(returns.end() - 10, returns.end());
  std::nth_element(last.begin(), last.begin() + 5, last.end());
  EXPECT_GT(last[5], -1500.0) << "median of the last 10 test returns, seed " << seed;
}

INSTANTIATE_TEST_SUITE_P(Seeds, PendulumSarsaLearning, ::testing::Values(1, 2, 3));

Rows without_wall_time(Rows rows) {
  for (auto& row : rows) row.erase(row.begin() + 5);
  return rows;
}

TEST(PendulumSarsaDeterminism, SameSeedSameOutputOtherSeedOtherOutput) {
  const std::string da = testing::temp_dir("det-a"), db = testing::temp_dir("det-b"),
                    dc = testing::temp_dir("det-c");
  const Rows a = run_sarsa(7, da), b = run_sarsa(7, db), c = run_sarsa(8, dc);
  ASSERT_EQ(a.size(), 30u);
  ASSERT_EQ(a[0].size(), 8u);
  EXPECT_EQ(without_wall_time(a), without_wall_time(b));
  EXPECT_NE(without_wall_time(a), without_wall_time(c));
  // Byte for byte too, once the wall-clock column (characters 80-94) is blanked out.
  auto blank = [](const std::string& file) {
    std::istringstream in(testing::read_file(file));
    std::string out;
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] != '#') {
        EXPECT_GE(line.size(), 95u);
        if (line.size() >= 95) line.replace(80, 15, 15, ' ');
      }
      out += line + "\n";
    }
    return out;
  };
  EXPECT_EQ(blank(da + "/sarsa-0.txt"), blank(db + "/sarsa-0.txt"));
}

}  // namespace
}  // namespace grl
