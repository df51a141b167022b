// experiment/approx_test fits a 2-D sum of sines (mapping/multisine, seed 0, target standard
// deviation about 0.24 over [0, 2]^2) with every projector/representation pair of cfg/approx/ to a
// stated root-mean-square error on 500 fresh test inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "grl/core/text.h"
#include "grl/experiments/experiment.h"
#include "support/test_util.h"

namespace grl {
namespace {

struct Fit {
  const char* config;
  double rmse;  // the stated error bound
};

class ApproxFit : public ::testing::TestWithParam<Fit> {};

TEST_P(ApproxFit, ReachesTheStatedError) {
  const Fit fit = GetParam();
  const std::string csv = testing::temp_dir(std::string("approx_") + fit.config) + "/test.csv";
  ConfigTree tree(ConfigTree::Options{false, 0, true, {}});
  tree.load_file(testing::source_path(std::string("cfg/approx/") + fit.config + ".yaml"));
  tree.override_value("experiment/file", csv);
  tree.instantiate();
  const Vector errors = tree.get<Experiment>("experiment")->run();
  ASSERT_EQ(errors.size(), 500);
  const double rmse = std::sqrt(errors.squaredNorm() / static_cast<double>(errors.size()));

  // The targets, from the CSV (in0, in1, target, approx, e), for the error of predicting the mean.
  std::ifstream in(csv);
  std::string line;
  double sum = 0, sum2 = 0, checked = 0;
  size_t n = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = text::split(line, ',');
    ASSERT_EQ(cells.size(), 5u) << line;
    const double target = std::stod(cells[2]), approx = std::stod(cells[3]), e = std::stod(cells[4]);
    EXPECT_NEAR(target - approx, e, 1e-9);
    sum += target;
    sum2 += target * target;
    checked += e * e;
    ++n;
  }
  ASSERT_EQ(n, 500u);
  const double stddev = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_GT(stddev, 0.2);  // the target is not flat
  EXPECT_NEAR(std::sqrt(checked / n), rmse, 1e-6);
  EXPECT_LT(rmse, fit.rmse) << fit.config << ": RMSE " << rmse << " (target standard deviation " << stddev << ")";
}

INSTANTIATE_TEST_SUITE_P(Cfg, ApproxFit,
                         ::testing::Values(Fit{"fourier", 0.03}, Fit{"rbf", 0.005}, Fit{"tc", 0.02},
                                           Fit{"ann", 0.05}, Fit{"llr", 0.01}, Fit{"ertree", 0.015}),
                         [](const ::testing::TestParamInfo<Fit>& info) { return std::string(info.param.config); });

}  // namespace
}  // namespace grl
