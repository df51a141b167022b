// Determinism of the core sample configurations, run through grld as users run them: the same
// configuration and seed give byte-identical output files (apart from the wall-clock column)
// on every run, and experiment/multi gives the same files whatever its thread count. The
// comparison between a Release and a Debug build is scripts/determinism (see docs/reliability.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <vector>

#include "support/test_util.h"

namespace grl::testing {
namespace {

namespace fs = std::filesystem;

// A short version of a sample configuration (the same overrides scripts/determinism uses).
std::string short_run(const std::string& file) {
  const std::string text = read_file(file);
  if (text.find("experiment/batch_learning") != std::string::npos)
    return "experiment/batches=2 experiment/batch_size=200 experiment/output=out";
  // Episodes of 0.45 s (15 steps) keep the planners (mcts, uct) short. A wrapper
  // (environment/pre/*) holds the modeled environment one level down.
  const bool wrapped = text.find("type: environment/pre/") != std::string::npos;
  std::string args = std::string("experiment/output=out experiment/environment/") +
                     (wrapped ? "environment/" : "") + "task/timeout=0.45";
  if (text.find("\n  trials: 1\n") == std::string::npos) args += " experiment/trials=3";
  if (text.find("\n  test_interval: 10\n") != std::string::npos) args += " experiment/test_interval=1";
  return args;
}

// Every output line with the 6th column (wall time) blanked; header lines kept.
std::string without_wall_time(const std::string& text) {
  std::istringstream in(text);
  std::ostringstream out;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') {
      std::istringstream cols(line);
      std::vector<std::string> c;
      for (std::string s; cols >> s;) c.push_back(s);
      if (c.size() >= 6) c[5] = "-";
      for (const std::string& s : c) out << s << ' ';
    } else {
      out << line;
    }
    out << '\n';
  }
  return out.str();
}

// Runs grld on `config` with output in `dir`; returns the contents of its output files
// (experiment rows, .txt, and transition logs, .csv) by name.
std::vector<std::pair<std::string, std::string>> run(const std::string& config,
                                                     const std::string& dir,
                                                     const std::string& extra) {
  std::string log;
  const int status = run_command("cd " + shell_quoted(dir) + " && " + binary_path("grld") +
                                     " -q -s 5 " + shell_quoted(config) + " " + extra,
                                 &log);
  EXPECT_EQ(status, 0) << config << ": " << log;
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const std::string suffix = name.size() > 4 ? name.substr(name.size() - 4) : "";
    if (suffix == ".txt") files.emplace_back(name, without_wall_time(read_file(e.path().string())));
    if (suffix == ".csv") files.emplace_back(name, read_file(e.path().string()));
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> pendulum_configs() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(source_path("cfg/pendulum")))
    if (e.path().extension() == ".yaml") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class SampleDeterminism : public ::testing::TestWithParam<std::string> {};

TEST_P(SampleDeterminism, TwoRunsWriteIdenticalFiles) {
  const std::string config = source_path("cfg/pendulum/" + GetParam());
  const auto a = run(config, temp_dir("det_a_" + GetParam()), short_run(config));
  const auto b = run(config, temp_dir("det_b_" + GetParam()), short_run(config));
  ASSERT_FALSE(a.empty()) << "no output file";
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].first, b[i].first);
    EXPECT_EQ(a[i].second, b[i].second) << a[i].first;
  }
}

INSTANTIATE_TEST_SUITE_P(Pendulum, SampleDeterminism, ::testing::ValuesIn(pendulum_configs()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param.substr(0, info.param.size() - 5);
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(MultiDeterminism, ThreadCountDoesNotChangeTheFiles) {
  const std::string config = source_path("cfg/multi/pendulum_sarsa_tc.yaml");
  const std::string brief = "experiment/instances=3 experiment/experiment/trials=6 "
                            "experiment/experiment/test_interval=1 experiment/experiment/output=out ";
  const auto one = run(config, temp_dir("det_multi_1"), brief + "experiment/threads=1");
  const auto two = run(config, temp_dir("det_multi_2"), brief + "experiment/threads=2");
  const auto three = run(config, temp_dir("det_multi_3"), brief + "experiment/threads=3");
  ASSERT_EQ(one.size(), 3u);  // one output file per instance
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, three);
  // The instances differ from each other (seed + i), so the comparison is not vacuous.
  EXPECT_NE(one[0].second, one[1].second);
}

}  // namespace
}  // namespace grl::testing
