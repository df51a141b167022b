// experiment/approx_test: the CSV lines, the returned errors and that the fit actually learns.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "grl/experiments/experiment.h"
#include "grl/policies/policy.h"
#include "grl/core/text.h"
#include "support/test_util.h"

namespace grl {
namespace {

std::string config(const std::string& file, int train) {
  return R"(
experiment:
  type: experiment/approx_test
  train_samples: )" + std::to_string(train) + R"(
  test_samples: 200
  file: )" + file + R"(
  input_min: [0, 0]
  input_max: [1, 2]
  projector:
    type: projector/tile_coding
    tilings: 16
    memory: 65536
    resolution: [0.25, 0.5]
  representation:
    type: representation/parameterized/linear
    init_min: [0]
    init_max: [0]
    memory: 65536
  mapping:
    type: mapping/multisine
    inputs: 2
    outputs: 1
    sines: 2
)";
}

std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(testing::read_file(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    for (const std::string& cell : text::split(line, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(ApproxTest, WritesOneLinePerTestSampleWithTargetApproximationAndError) {
  const std::string dir = testing::temp_dir("approx_lines");
  const std::string file = dir + "/fit.csv";
  auto tree = testing::build(config(file, 2000), 3);
  auto* experiment = tree->get<Experiment>("experiment");
  auto* mapping = tree->get<Mapping>("experiment/mapping");
  ASSERT_NE(experiment, nullptr);
  const Vector errors = experiment->run();
  const auto rows = read_csv(file);
  ASSERT_EQ(rows.size(), 200u);
  ASSERT_EQ(errors.size(), 200);
  Vector x(2), y;
  for (size_t s = 0; s < rows.size(); ++s) {
    ASSERT_EQ(rows[s].size(), 5u);  // in (2), target, approx, error
    EXPECT_GE(rows[s][0], 0.0);
    EXPECT_LT(rows[s][0], 1.0);
    EXPECT_GE(rows[s][1], 0.0);
    EXPECT_LT(rows[s][1], 2.0);
    x << rows[s][0], rows[s][1];
    mapping->read(x, &y);
    EXPECT_NEAR(rows[s][2], y[0], 1e-12) << "target column is the mapping's value";
    EXPECT_NEAR(rows[s][4], rows[s][2] - rows[s][3], 1e-12) << "error = target - approximation";
    EXPECT_NEAR(errors[static_cast<Eigen::Index>(s)], rows[s][4], 1e-12);
  }
}

double rms(const Vector& e) { return std::sqrt(e.squaredNorm() / static_cast<double>(e.size())); }

TEST(ApproxTest, TrainingReducesTheErrorFarBelowTheUntrainedOne) {
  const std::string dir = testing::temp_dir("approx_learn");
  // Zero-initialised weights and no training: the error is the function itself.
  const Vector untrained = testing::build(config(dir + "/a.csv", 0), 5)->get<Experiment>("experiment")->run();
  const Vector trained = testing::build(config(dir + "/b.csv", 5000), 5)->get<Experiment>("experiment")->run();
  ASSERT_GT(rms(untrained), 0.05);
  EXPECT_LT(rms(trained), 0.25 * rms(untrained));
}

TEST(ApproxTest, SameSeedSameFileDifferentSeedDifferentFile) {
  const std::string dir = testing::temp_dir("approx_seed");
  testing::build(config(dir + "/a.csv", 500), 7)->get<Experiment>("experiment")->run();
  testing::build(config(dir + "/b.csv", 500), 7)->get<Experiment>("experiment")->run();
  testing::build(config(dir + "/c.csv", 500), 8)->get<Experiment>("experiment")->run();
  EXPECT_EQ(testing::read_file(dir + "/a.csv"), testing::read_file(dir + "/b.csv"));
  EXPECT_NE(testing::read_file(dir + "/a.csv"), testing::read_file(dir + "/c.csv"));
}

TEST(ApproxTest, RejectsMismatchedInputBox) {
  const std::string error = testing::build_error(R"(
experiment:
  type: experiment/approx_test
  input_min: [0, 0]
  input_max: [1]
  projector: {type: projector/tile_coding, resolution: [1, 1]}
  representation: {type: representation/parameterized/linear}
  mapping: {type: mapping/multisine, inputs: 2}
)");
  EXPECT_NE(error.find("input_max"), std::string::npos) << error;
  EXPECT_NE(error.find("experiment"), std::string::npos) << error;
}

}  // namespace
}  // namespace grl
