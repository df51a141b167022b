// experiment/online_learning (algorithm facts B.9, config facts 4.1): the episode loop, test
// episodes, output columns and files, runs, save/load, and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "grl/agents/agent.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/experiments/experiment.h"
#include "support/test_util.h"

namespace grl {
namespace {

// Episodes of `length` steps (then a timeout). The reward of every step is 1 + 10 * test, so
// test sub-episodes can be told apart in the output. Records the `test` argument of each start.
class CounterEnvironment : public Environment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("length", "Steps per episode", 3).min(1));
  }
  void configure(Configuration& config) override { length_ = config.get<int>("length"); }
  void start(int test, Observation* obs) override {
    starts.push_back(test);
    test_ = test;
    k_ = 0;
    obs->v = Vector::Zero(1);
  }
  double step(const Vector& action, Observation* obs, double* reward, int* terminal) override {
    ++k_;
    obs->v = Vector::Constant(1, k_);
    *reward = 1 + 10 * test_;
    *terminal = k_ >= length_ ? kTimeout : kContinue;
    return 1.0;
  }
  std::vector<int> starts;

 private:
  int length_ = 3, test_ = 0, k_ = 0;
};
GRL_REGISTER_TYPE(CounterEnvironment, "environment/comp_test_counter",
                  "Test-only fixed-length episodes");

class CountingAgent : public Agent {
 public:
  void start(const Observation& obs, Action* action) override {
    ++starts;
    action->v = Vector::Zero(1);
  }
  void step(double tau, const Observation& obs, double reward, Action* action) override { ++steps; }
  void end(double tau, const Observation& obs, double reward) override {}
  int starts = 0, steps = 0;
};
GRL_REGISTER_TYPE(CountingAgent, "agent/comp_test_counting",
                  "Test-only agent counting its episodes");

// Pendulum dynamics that turn NaN once the time component reaches `time`.
class NanDynamics : public Dynamics {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("time", "When to produce NaN", 0.1));
  }
  void configure(Configuration& config) override { time_ = config.get<double>("time"); }
  void eval(const Vector& x, const Vector& u, Vector* xd) const override {
    (*xd)[0] = x[1];
    (*xd)[1] = x[2] >= time_ ? kNaN : u[0];
    (*xd)[2] = 1;
  }

 private:
  double time_ = 0.1;
};
GRL_REGISTER_TYPE(NanDynamics, "dynamics/comp_test_nan", "Test-only dynamics that diverge");

using Rows = std::vector<std::vector<double>>;

Rows read_rows(const std::string& file) {
  std::istringstream in(testing::read_file(file));
  Rows rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<double> row;
    for (double d; ls >> d;) row.push_back(d);
    rows.push_back(row);
  }
  return rows;
}

// Every column except the wall-clock time (column 6).
Rows without_wall_time(Rows rows) {
  for (auto& row : rows)
    if (row.size() >= 6) row.erase(row.begin() + 5);
  return rows;
}

std::string counter_yaml(const std::string& output, const std::string& params) {
  return "experiment:\n"
         "  type: experiment/online_learning\n"
         "  output: " +
         output + "\n" + params +
         "  environment: {type: environment/comp_test_counter, length: 3}\n"
         "  agent: {type: agent/comp_test_counting}\n"
         "  test_agent: {type: agent/comp_test_counting}\n";
}

struct Experimented {
  std::unique_ptr<ConfigTree> tree;
  Experiment* experiment = nullptr;
  Vector curve;
};

Experimented run_yaml(const std::string& yaml, uint64_t seed = 0) {
  Experimented r;
  r.tree = testing::build(yaml, seed);
  r.experiment = r.tree->get<Experiment>("experiment");
  EXPECT_NE(r.experiment, nullptr);
  r.curve = r.experiment->run();
  return r;
}

// A configuration file with overrides (path=value), built and run in process.
Experimented run_file(const std::string& file,
                      const std::vector<std::pair<std::string, std::string>>& overrides,
                      uint64_t seed = 0, bool run = true) {
  ConfigTree::Options options;
  options.seed = seed;
  options.seed_given = true;
  Experimented r;
  r.tree = std::make_unique<ConfigTree>(options);
  r.tree->load_file(file);
  for (const auto& [path, value] : overrides) r.tree->override_value(path, value);
  r.tree->instantiate();
  r.experiment = r.tree->get<Experiment>("experiment");
  if (run) r.curve = r.experiment->run();
  return r;
}

TEST(OnlineLearning, TrialsCountTestEpisodes) {
  const std::string dir = testing::temp_dir("ol-trials");
  Experimented r = run_yaml(counter_yaml(dir + "/out", "  trials: 2000\n  test_interval: 10\n"));
  const Rows rows = read_rows(dir + "/out-0.txt");
  // 2000 episodes: 1819 learning and 181 test episodes, one line per test episode.
  ASSERT_EQ(rows.size(), 181u);
  EXPECT_EQ(r.curve.size(), 181);
  for (size_t i = 0; i < rows.size(); ++i) {
    ASSERT_GE(rows[i].size(), 6u);
    const double learned = 10.0 * static_cast<double>(i + 1);
    EXPECT_EQ(rows[i][0], learned) << "line " << i;      // learning episodes so far
    EXPECT_EQ(rows[i][1], 3 * learned) << "line " << i;  // learning steps so far
    EXPECT_DOUBLE_EQ(rows[i][2], 3 * 11.0);              // a test episode: reward 11 per step
    EXPECT_DOUBLE_EQ(rows[i][3], 3.0);                   // episode time = steps (discrete time)
    EXPECT_DOUBLE_EQ(rows[i][4], 11.0);                  // reward per time
    EXPECT_GE(rows[i][5], 0.0);                          // wall time
  }
  // The test agent ran the test episodes, which started with test = 1.
  EXPECT_EQ(r.tree->get<CountingAgent>("experiment/agent")->starts, 1819);
  EXPECT_EQ(r.tree->get<CountingAgent>("experiment/test_agent")->starts, 181);
  const auto& starts = r.tree->get<CounterEnvironment>("experiment/environment")->starts;
  ASSERT_EQ(starts.size(), 2000u);
  for (size_t tt = 0; tt < starts.size(); ++tt)
    ASSERT_EQ(starts[tt], tt % 11 == 10 ? 1 : 0) << "episode " << tt;
  // Learning agents learn from every step, including the last (timeout) one.
  EXPECT_EQ(r.tree->get<CountingAgent>("experiment/agent")->steps, 1819 * 3);
}

TEST(OnlineLearning, OutputLinesHaveColumnsOfWidth15AndAHeader) {
  const std::string dir = testing::temp_dir("ol-format");
  run_yaml(counter_yaml(dir + "/out", "  trials: 11\n  test_interval: 10\n"));
  std::istringstream in(testing::read_file(dir + "/out-0.txt"));
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(header.substr(0, 1), "#");
  EXPECT_NE(header.find("Trial"), std::string::npos);
  EXPECT_NE(header.find("Wall time"), std::string::npos);
  // Six right-aligned columns of width 15, separated by one space.
  auto field = [](const std::string& s) { return std::string(15 - s.size(), ' ') + s; };
  ASSERT_GE(line.size(), 6 * 16 - 1u);
  EXPECT_EQ(line.substr(0, 15), field("10"));
  EXPECT_EQ(line.substr(16, 15), field("30"));
  EXPECT_EQ(line.substr(32, 15), field("33.000"));
  EXPECT_EQ(line.substr(48, 15), field("3.000"));
  EXPECT_EQ(line.substr(64, 15), field("11.000"));
  EXPECT_EQ(line[15], ' ');
}

// The header names every column of the rows, including those the environment's report appends
// (environment/modeled: the learning episodes' simulated time and the jerk statistic).
TEST(OnlineLearning, TheHeaderNamesEveryColumnOfTheRows) {
  const std::string dir = testing::temp_dir("ol-header");
  run_file(std::string(GRL_SOURCE_DIR) + "/cfg/pendulum/random.yaml",
           {{"experiment/trials", "2"}, {"experiment/output", dir + "/out"}});
  std::istringstream in(testing::read_file(dir + "/out-0.txt"));
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  ASSERT_EQ(header.substr(0, 1), "#");
  // Fields of 15 characters and a separating space, like the values under them.
  std::vector<std::string> names;
  for (size_t at = 0; at < header.size(); at += 16) {
    std::string name = header.substr(at, 15);
    if (at == 0) name[0] = ' ';
    names.push_back(name.substr(name.find_first_not_of(' ')));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"Trial", "Steps", "Episode reward", "Episode time", "Reward/s",
                                             "Wall time", "Learn sim time", "Jerk"}));
  std::istringstream values(line);
  size_t columns = 0;
  for (std::string v; values >> v;) ++columns;
  EXPECT_EQ(columns, names.size()) << header << "\n" << line;
  EXPECT_EQ(header.size(), line.size());
}

TEST(OnlineLearning, TestTrialsAreAveragedAndStartWithTheirIndex) {
  const std::string dir = testing::temp_dir("ol-test-trials");
  Experimented r =
      run_yaml(counter_yaml(dir + "/out", "  trials: 6\n  test_interval: 2\n  test_trials: 2\n"));
  const auto& starts = r.tree->get<CounterEnvironment>("experiment/environment")->starts;
  EXPECT_EQ(starts, (std::vector<int>{0, 0, 1, 2, 0, 0, 1, 2}));
  const Rows rows = read_rows(dir + "/out-0.txt");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0][2], (3 * 11.0 + 3 * 21.0) / 2);  // average of the two sub-episodes
  EXPECT_EQ(rows[0][1], 6);                                 // test steps are not counted
  EXPECT_EQ(rows[1][0], 4);
}

TEST(OnlineLearning, WithoutTestsEveryEpisodeIsLogged) {
  const std::string dir = testing::temp_dir("ol-no-tests");
  Experimented r = run_yaml(counter_yaml(dir + "/out", "  trials: 5\n  test_interval: -1\n"));
  const Rows rows = read_rows(dir + "/out-0.txt");
  ASSERT_EQ(rows.size(), 5u);
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], static_cast<double>(i));  // trial = tt
    EXPECT_EQ(rows[i][1], 3.0 * (i + 1));           // steps so far
    EXPECT_DOUBLE_EQ(rows[i][2], 3.0);              // learning episodes: reward 1 per step
  }
  EXPECT_EQ(r.tree->get<CountingAgent>("experiment/test_agent")->starts, 0);
  // test_interval 0: every episode is a test, no learning steps.
  Experimented all = run_yaml(counter_yaml(dir + "/all", "  trials: 4\n  test_interval: 0\n"));
  const Rows t = read_rows(dir + "/all-0.txt");
  ASSERT_EQ(t.size(), 4u);
  for (const auto& row : t) {
    EXPECT_EQ(row[0], 0);
    EXPECT_EQ(row[1], 0);
  }
  EXPECT_EQ(all.tree->get<CountingAgent>("experiment/agent")->starts, 0);
}

TEST(OnlineLearning, StepsLimitIsCheckedAtEpisodeBoundaries) {
  const std::string dir = testing::temp_dir("ol-steps");
  run_yaml(counter_yaml(dir + "/out", "  trials: 0\n  steps: 7\n  test_interval: -1\n"));
  const Rows rows = read_rows(dir + "/out-0.txt");
  ASSERT_EQ(rows.size(), 3u);  // 3, 6, then 9 >= 7 stops
  EXPECT_EQ(rows.back()[1], 9);
  // Both limits: whichever comes first.
  run_yaml(counter_yaml(dir + "/both", "  trials: 2\n  steps: 100\n  test_interval: -1\n"));
  EXPECT_EQ(read_rows(dir + "/both-0.txt").size(), 2u);
}

TEST(OnlineLearning, NoOutputWritesNoFiles) {
  const std::string dir = testing::temp_dir("ol-none");
  const std::string cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  run_yaml(counter_yaml("\"\"", "  trials: 3\n  test_interval: -1\n"));
  std::filesystem::current_path(cwd);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

const std::vector<std::pair<std::string, std::string>> kQuickRandom = {
    {"experiment/trials", "4"}, {"experiment/test_interval", "-1"}};

TEST(OnlineLearning, RunsHaveTheirOwnStreamsAndARunAloneEqualsItInAMultiRun) {
  const std::string dir = testing::temp_dir("ol-runs");
  const std::string cfg = testing::source_path("cfg/pendulum/random.yaml");
  auto overrides = kQuickRandom;
  overrides.push_back({"experiment/runs", "3"});
  overrides.push_back({"experiment/output", dir + "/multi"});
  run_file(cfg, overrides, 5);
  const Rows r0 = without_wall_time(read_rows(dir + "/multi-0.txt"));
  const Rows r1 = without_wall_time(read_rows(dir + "/multi-1.txt"));
  const Rows r2 = without_wall_time(read_rows(dir + "/multi-2.txt"));
  ASSERT_EQ(r0.size(), 4u);
  ASSERT_EQ(r1.size(), 4u);
  ASSERT_EQ(r2.size(), 4u);
  EXPECT_NE(r0, r1);  // random actions differ between runs
  EXPECT_NE(r1, r2);
  EXPECT_NE(r0[0][2], r1[0][2]);
  // Run 1 alone.
  auto alone = kQuickRandom;
  alone.push_back({"experiment/run_offset", "1"});
  alone.push_back({"experiment/output", dir + "/alone"});
  run_file(cfg, alone, 5);
  EXPECT_FALSE(std::filesystem::exists(dir + "/alone-0.txt"));
  EXPECT_EQ(without_wall_time(read_rows(dir + "/alone-1.txt")), r1);
  // Run 0 alone (the default) equals run 0 of the multi-run.
  auto first = kQuickRandom;
  first.push_back({"experiment/output", dir + "/first"});
  run_file(cfg, first, 5);
  EXPECT_EQ(without_wall_time(read_rows(dir + "/first-0.txt")), r0);
  // Another seed gives other runs.
  auto other = first;
  other.back().second = dir + "/other";
  run_file(cfg, other, 6);
  EXPECT_NE(without_wall_time(read_rows(dir + "/other-0.txt")), r0);
}

TEST(OnlineLearning, OutputFilesAreNamedFromOutputRunAndIdentity) {
  const std::string dir = testing::temp_dir("ol-names");
  Experimented r =
      run_yaml(counter_yaml(dir + "/sub/exp", "  trials: 2\n  runs: 2\n  run_offset: 3\n"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/sub/exp.yaml"));  // the directory is created
  EXPECT_TRUE(std::filesystem::exists(dir + "/sub/exp-3.txt"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/sub/exp-4.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/sub/exp-0.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/sub/exp-3.txt.part"));
  // An identity (set by experiment/multi for parallel copies) is appended to both.
  r.experiment->reconfigure(Configuration{{"identity", std::string("@7")}});
  r.experiment->run();
  EXPECT_TRUE(std::filesystem::exists(dir + "/sub/exp@7.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/sub/exp-3@7.txt"));
}

std::vector<std::pair<std::string, std::string>> quick_sarsa(const std::string& output,
                                                             int trials) {
  return {{"experiment/trials", std::to_string(trials)}, {"experiment/output", output}};
}

TEST(OnlineLearning, WrittenConfigurationReloadsAndReproducesTheRun) {
  const std::string dir = testing::temp_dir("ol-yaml");
  const std::string cfg = testing::source_path("cfg/pendulum/sarsa_tc.yaml");
  run_file(cfg, quick_sarsa(dir + "/first", 33), 3);
  const Rows first = without_wall_time(read_rows(dir + "/first-0.txt"));
  ASSERT_EQ(first.size(), 3u);
  const std::string yaml = testing::read_file(dir + "/first.yaml");
  EXPECT_NE(yaml.find("predictor/sarsa"), std::string::npos);
  // Rebuild from the written file (with another output) and run again.
  Experimented again = run_file(dir + "/first.yaml", {{"experiment/output", dir + "/again"}}, 3);
  EXPECT_EQ(without_wall_time(read_rows(dir + "/again-0.txt")), first);
}

TEST(OnlineLearning, SavedPolicyReproducesTheSavedTestReturn) {
  const std::string dir = testing::temp_dir("ol-save");
  const std::string cfg = testing::source_path("cfg/pendulum/sarsa_tc.yaml");
  // 22 episodes: the last (tt = 21) is a test episode, so the saved Q is the tested one.
  auto save = quick_sarsa(dir + "/learn", 22);
  save.push_back({"experiment/save_every", "run"});
  run_file(cfg, save, 4);
  const Rows learned = read_rows(dir + "/learn-0.txt");
  ASSERT_EQ(learned.size(), 2u);
  const std::string dat = dir + "/learn-run0-_experiment_agent_policy_representation.dat";
  ASSERT_TRUE(std::filesystem::exists(dat)) << dat;
  // A fresh run (another seed, so other initial weights) that loads it and only tests.
  auto load = quick_sarsa(dir + "/replay", 1);
  load.push_back({"experiment/test_interval", "0"});
  load.push_back({"experiment/load_file", dir + "/learn-run0"});
  run_file(cfg, load, 99);
  const Rows replay = read_rows(dir + "/replay-0.txt");
  ASSERT_EQ(replay.size(), 1u);
  EXPECT_EQ(replay[0][2], learned[1][2]);
  // Without loading, the same fresh run gives another return.
  auto fresh = quick_sarsa(dir + "/fresh", 1);
  fresh.push_back({"experiment/test_interval", "0"});
  run_file(cfg, fresh, 99);
  EXPECT_NE(read_rows(dir + "/fresh-0.txt")[0][2], learned[1][2]);
  // save_every test: one file per test episode; "$run" in load_file is the run index.
  auto tests = quick_sarsa(dir + "/tests", 22);
  tests.push_back({"experiment/save_every", "test"});
  run_file(cfg, tests, 4);
  EXPECT_TRUE(std::filesystem::exists(
      dir + "/tests-run0-trial10-_experiment_agent_policy_representation.dat"));
  EXPECT_TRUE(std::filesystem::exists(
      dir + "/tests-run0-trial21-_experiment_agent_policy_representation.dat"));
  auto by_run = quick_sarsa(dir + "/byrun", 1);
  by_run.push_back({"experiment/test_interval", "0"});
  by_run.push_back({"experiment/load_file", dir + "/learn-run$run"});
  run_file(cfg, by_run, 99);
  EXPECT_EQ(read_rows(dir + "/byrun-0.txt")[0][2], learned[1][2]);
}

TEST(OnlineLearning, UnwritableOutputDirectoryIsAClearError) {
  const std::string dir = testing::temp_dir("ol-unwritable");
  { std::ofstream(dir + "/file.txt") << "not a directory\n"; }
  const std::string output = dir + "/file.txt/sub/out";
  Experimented r;
  r.tree = testing::build(counter_yaml(output, "  trials: 2\n"));
  try {
    r.tree->get<Experiment>("experiment")->run();
    FAIL() << "writing under a regular file should fail";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(dir + "/file.txt/sub"), std::string::npos) << what;
    EXPECT_NE(what.find("cannot create"), std::string::npos) << what;
  }
}

TEST(OnlineLearning, NanFromTheEnvironmentIsReportedWithPathAndStep) {
  Experimented r;
  r.tree = testing::build(
      "experiment:\n"
      "  type: experiment/online_learning\n"
      "  trials: 1\n"
      "  environment:\n"
      "    type: environment/modeled\n"
      "    model:\n"
      "      type: model/dynamical\n"
      "      control_step: 0.03\n"
      "      integration_steps: 5\n"
      "      dynamics: {type: dynamics/comp_test_nan, time: 0.1}\n"
      "    task: {type: task/pendulum/swingup}\n"
      "  agent:\n"
      "    type: agent/fixed\n"
      "    policy: {type: mapping/policy/random, output_min: [-3], output_max: [3]}\n");
  try {
    r.tree->get<Experiment>("experiment")->run();
    FAIL() << "a NaN state should stop the run";
  } catch (const NumericError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.path(), "experiment/environment");
    EXPECT_NE(what.find("experiment/environment"), std::string::npos) << what;
    // Substeps of 0.006 s: the first evaluation at t >= 0.1 is in control step 4 (0.09-0.12).
    EXPECT_NE(what.find("step 4"), std::string::npos) << what;
    EXPECT_NE(what.find("not finite"), std::string::npos) << what;
  }
}

TEST(OnlineLearning, TestAgentIsRequiredWithTests) {
  const std::string e = testing::build_error(
      "experiment:\n  type: experiment/online_learning\n  test_interval: 10\n"
      "  environment: {type: environment/comp_test_counter}\n"
      "  agent: {type: agent/comp_test_counting}\n");
  EXPECT_NE(e.find("test_agent"), std::string::npos) << e;
  EXPECT_NE(e.find("experiment"), std::string::npos) << e;
}

}  // namespace
}  // namespace grl
