// cfg/cart_pole/pid.yaml: the PID controller balances the cart-pole for every whole episode.
#include <gtest/gtest.h>

#include <sstream>

#include "grl/core/tree.h"
#include "grl/experiments/experiment.h"
#include "support/test_util.h"

namespace grl {
namespace {

TEST(CartPolePid, BalancesForTheWholeEpisode) {
  const std::string dir = testing::temp_dir("cart_pole_pid");
  ConfigTree::Options options;
  options.seed = 1;
  options.seed_given = true;
  ConfigTree tree(options);
  tree.load_file(testing::source_path("cfg/cart_pole/pid.yaml"));
  tree.override_value("experiment/output", dir + "/pid");
  tree.instantiate();
  const Vector curve = tree.get<Experiment>("experiment")->run();
  ASSERT_EQ(curve.size(), 10);
  std::istringstream in(testing::read_file(dir + "/pid-0.txt"));
  int episodes = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    double trial, steps, reward, time;
    words >> trial >> steps >> reward >> time;
    EXPECT_DOUBLE_EQ(time, 200) << line;  // no failure before the 9.99 s timeout
    EXPECT_GT(reward, 190) << line;       // at most 1 per step, less the distance from the center
    ++episodes;
  }
  EXPECT_EQ(episodes, 10);
}

}  // namespace
}  // namespace grl
