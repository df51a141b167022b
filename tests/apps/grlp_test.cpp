// scripts/grlp: learning curves with the mean and 95% confidence band over runs, on generated
// run files whose statistics are known.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "grl/visualizations/canvas.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

bool have_matplotlib() {
  std::string out;
  return run_command("/usr/bin/python3 -c 'import matplotlib'", &out) == 0;
}

// Run r of 3: episode reward -1000 + 40 t + offset[r] at trial t (offsets -10, 0, 10).
void write_runs(const std::string& base, int trials) {
  const double offset[3] = {-10, 0, 10};
  for (int r = 0; r < 3; ++r) {
    std::ofstream f(base + "-" + std::to_string(r) + ".txt");
    f << "#          Trial           Steps  Episode reward    Episode time        Reward/s       "
         "Wall time\n";
    for (int t = 0; t < trials - r; ++t)  // runs of different length: cut to the shortest
      f << t << ' ' << 100 * (t + 1) << ' ' << -1000 + 40 * t + offset[r] << " 3 "
        << (-1000 + 40 * t) / 3.0 << " 0.1\n";
  }
}

std::vector<std::vector<double>> table(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("grlp:", 0) == 0) continue;
    std::istringstream f(line);
    std::vector<double> row;
    for (double v; f >> v;) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

TEST(Grlp, MeanAndConfidenceBandOverRuns) {
  if (!have_matplotlib()) GTEST_SKIP() << "python3-matplotlib not installed";
  const std::string dir = temp_dir("grlp");
  write_runs(dir + "/exp", 12);
  std::string out;
  ASSERT_EQ(run_command(source_path("scripts/grlp") + " --table " + shell_quoted(dir + "/exp") +
                            " 2>/dev/null",
                        &out),
            0)
      << out;
  EXPECT_NE(out.find("# x mean low high (runs: 3)"), std::string::npos) << out;
  const auto rows = table(out);
  ASSERT_EQ(rows.size(), 10u) << out;  // the shortest run has 10 episodes
  // Sample standard deviation 10, n = 3: half width t(0.975, 2) * 10 / sqrt(3) = 4.303 * 5.7735.
  const double half = 4.303 * 10 / std::sqrt(3.0);
  for (size_t t = 0; t < rows.size(); ++t) {
    ASSERT_EQ(rows[t].size(), 4u);
    EXPECT_EQ(rows[t][0], static_cast<double>(t));
    EXPECT_NEAR(rows[t][1], -1000 + 40.0 * t, 1e-6);
    EXPECT_NEAR(rows[t][2], -1000 + 40.0 * t - half, 1e-3);
    EXPECT_NEAR(rows[t][3], -1000 + 40.0 * t + half, 1e-3);
  }
  // Both pictures, next to the base name.
  int w = 0, h = 0;
  std::vector<uint8_t> rgb;
  ASSERT_TRUE(decode_png(read_file(dir + "/exp.png"), &w, &h, &rgb));
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 360);
  EXPECT_NE(read_file(dir + "/exp.svg").find("<svg"), std::string::npos);
}

TEST(Grlp, StepsAxisAndSingleRun) {
  if (!have_matplotlib()) GTEST_SKIP() << "python3-matplotlib not installed";
  const std::string dir = temp_dir("grlp_steps");
  write_runs(dir + "/exp", 5);
  std::string out;
  ASSERT_EQ(
      run_command(source_path("scripts/grlp") + " --table --x steps --y reward_per_second -o " +
                      shell_quoted(dir + "/one.svg") + " " + shell_quoted(dir + "/exp-1.txt") +
                      " 2>/dev/null",
                  &out),
      0)
      << out;
  const auto rows = table(out);
  ASSERT_EQ(rows.size(), 4u);
  for (size_t t = 0; t < rows.size(); ++t) {
    EXPECT_EQ(rows[t][0], 100.0 * (t + 1));
    EXPECT_NEAR(rows[t][1], (-1000 + 40.0 * t) / 3, 1e-3);  // the file has 6 digits
    EXPECT_EQ(rows[t][2], rows[t][1]);                      // one run: no band
  }
  EXPECT_NE(read_file(dir + "/one.svg").find("<svg"), std::string::npos);
  EXPECT_EQ(read_file(dir + "/one.png"), "");
}

TEST(Grlp, BadInputsAreNamed) {
  if (!have_matplotlib()) GTEST_SKIP() << "python3-matplotlib not installed";
  const std::string dir = temp_dir("grlp_bad");
  std::ofstream(dir + "/bad-0.txt") << "# header\n1 2 three 4 5 6\n";
  std::string out;
  EXPECT_NE(run_command(source_path("scripts/grlp") + " " + shell_quoted(dir + "/bad-0.txt"), &out),
            0);
  EXPECT_NE(out.find("bad-0.txt:2: expected numbers, found '1 2 three 4 5 6'"), std::string::npos)
      << out;
  EXPECT_NE(run_command(source_path("scripts/grlp") + " " + shell_quoted(dir + "/missing"), &out),
            0);
  EXPECT_NE(out.find("is neither a file nor the base name"), std::string::npos) << out;
}

}  // namespace
}  // namespace grl::testing
