// agent/dyna with background planning threads (threads > 0), the threaded code that the
// ThreadSanitizer run (tsan preset, grl_thread_tests) checks together with experiment/multi.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "grl/agents/agent.h"
#include "grl/core/tree.h"
#include "grl/experiments/experiment.h"
#include "support/test_util.h"

namespace grl {
namespace {

std::unique_ptr<ConfigTree> dyna_tree(const std::string& output, int threads, int runs = 2) {
  ConfigTree::Options options;
  options.seed = 5;
  options.seed_given = true;
  auto tree = std::make_unique<ConfigTree>(options);
  tree->load_file(testing::source_path("cfg/pendulum/dyna_llr.yaml"));
  tree->override_value("experiment/trials", "22");
  tree->override_value("experiment/runs", std::to_string(runs));
  tree->override_value("experiment/output", output);
  tree->override_value("experiment/agent/threads", std::to_string(threads));
  // Small enough for the ThreadSanitizer run: fewer planning steps and stored samples.
  tree->override_value("experiment/agent/planning_steps", "10");
  tree->override_value("experiment/agent/planning_horizon", "20");
  tree->override_value("experiment/agent/model/projector/samples", "1000");
  tree->instantiate();
  return tree;
}

// The numbers agent/dyna reports: mean real reward, mean planning reward, planned steps.
std::vector<double> report_of(const Agent& agent) {
  std::ostringstream os;
  agent.report(os);
  std::istringstream in(os.str());
  std::vector<double> out;
  for (double x; in >> x;) out.push_back(x);
  return out;
}

TEST(DynaThreads, BackgroundPlanningLearnsFromSimulatedStepsAndStopsCleanly) {
  const std::string dir = testing::temp_dir("dyna_threads");
  auto tree = dyna_tree(dir + "/dyna", 2);
  auto* experiment = tree->get<Experiment>("experiment");
  auto* agent = tree->get<Agent>("experiment/agent");
  ASSERT_NE(experiment, nullptr);
  ASSERT_NE(agent, nullptr);
  // Two runs: the second resets the agent, which stops its threads; they restart with the run.
  const Vector result = experiment->run();
  EXPECT_TRUE(result.allFinite());
  const std::vector<double> report = report_of(*agent);
  ASSERT_EQ(report.size(), 3u);
  std::vector<std::string> names;
  agent->report_columns(&names);
  EXPECT_EQ(names, (std::vector<std::string>{"Real reward", "Model reward", "Planned steps"}));
  EXPECT_TRUE(std::isfinite(report[0]) && std::isfinite(report[1]));
  EXPECT_GT(report[2], 0) << "the planning threads simulated no step";
  for (int run = 0; run < 2; ++run) {
    // 22 trials with a test episode every 10: two test rows.
    std::istringstream rows(testing::read_file(dir + "/dyna-" + std::to_string(run) + ".txt"));
    int n = 0;
    for (std::string line; std::getline(rows, line);)
      if (!line.empty() && line[0] != '#') ++n;
    EXPECT_EQ(n, 2) << "run " << run;
  }
  tree.reset();  // joins the planning threads
}

TEST(DynaThreads, SynchronousPlanningIsReproducible) {
  const std::string dir = testing::temp_dir("dyna_sync");
  dyna_tree(dir + "/a", 0, 1)->get<Experiment>("experiment")->run();
  dyna_tree(dir + "/b", 0, 1)->get<Experiment>("experiment")->run();
  const std::string a = testing::read_file(dir + "/a-0.txt"), b = testing::read_file(dir + "/b-0.txt");
  ASSERT_FALSE(a.empty());
  // Same seed, no threads: identical rows apart from the wall-time column.
  auto strip = [](const std::string& text) {
    std::istringstream in(text);
    std::string out;
    for (std::string line; std::getline(in, line);) {
      std::istringstream words(line);
      int column = 0;
      for (std::string w; words >> w; ++column)
        if (column != 5) out += w + " ";
      out += "\n";
    }
    return out;
  };
  EXPECT_EQ(strip(a), strip(b));
}

}  // namespace
}  // namespace grl
