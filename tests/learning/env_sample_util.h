// Runs a sample configuration (cfg/<task>/<algo>.yaml) with a fixed seed and overrides, and
// returns its learning curve (the reported episode returns of the last run).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "grl/agents/agent.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/policies/policy.h"
#include "grl/experiments/experiment.h"
#include "support/test_util.h"

namespace grl::testing {

// A sample configuration loaded with a fixed seed and no output file, not yet instantiated.
inline std::unique_ptr<ConfigTree> load_sample(const std::string& cfg, uint64_t seed) {
  ConfigTree::Options options;
  options.seed = seed;
  options.seed_given = true;
  auto tree = std::make_unique<ConfigTree>(options);
  tree->load_file(source_path(cfg));
  tree->override_value("experiment/output", "\"\"");
  return tree;
}

// The numeric rows of an online_learning output file (comment lines left out).
inline std::vector<std::vector<double>> read_rows(const std::string& file) {
  std::istringstream in(read_file(file));
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<double> row;
    for (double d; ls >> d;) row.push_back(d);
    rows.push_back(row);
  }
  return rows;
}

inline Vector run_sample(const std::string& cfg, uint64_t seed,
                         const std::vector<std::pair<std::string, std::string>>& overrides) {
  auto tree = load_sample(cfg, seed);
  for (const auto& [path, value] : overrides) tree->override_value(path, value);
  tree->instantiate();
  auto* experiment = tree->get<Experiment>("experiment");
  EXPECT_NE(experiment, nullptr);
  if (experiment == nullptr) return Vector();
  return experiment->run();
}

// The rows of the output file of a sample run (one per greedy test episode: learning episodes
// so far, learning steps so far, test return, test episode time or steps, ...), written into a
// fresh temporary directory named after `name`.
inline std::vector<std::vector<double>> run_sample_rows(
    const std::string& cfg, uint64_t seed,
    std::vector<std::pair<std::string, std::string>> overrides, const std::string& name) {
  const std::string out = temp_dir(name) + "/out";
  overrides.emplace_back("experiment/output", "\"" + out + "\"");
  run_sample(cfg, seed, overrides);
  return read_rows(out + "-0.txt");
}

// Learns with a sample for `trials` episodes and returns {max over the actions of the learned
// Q-value of the first greedy test observation, discounted return (with gamma) of one greedy
// test episode from there}: a value-prediction check for tasks whose control is not learned
// within the test budget. Untrained values lie in the initialisation range.
inline std::pair<double, double> start_value_and_return(const std::string& cfg, uint64_t seed,
                                                        int trials, double gamma) {
  auto tree = load_sample(cfg, seed);
  tree->override_value("experiment/trials", std::to_string(trials));
  tree->instantiate();
  auto* experiment = tree->get<Experiment>("experiment");
  auto* env = tree->get<Environment>("experiment/environment");
  auto* agent = tree->get<Agent>("experiment/test_agent");
  auto* q = tree->get<ValuePolicy>("experiment/test_agent/policy");
  EXPECT_TRUE(experiment && env && agent && q);
  if (!(experiment && env && agent && q)) return {kNaN, kNaN};
  experiment->run();
  Observation obs;
  Action action;
  env->start(1, &obs);
  Vector values;
  q->values(obs, &values);
  agent->start(obs, &action);
  double ret = 0, discount = 1;
  for (int terminal = 0, k = 0; terminal == 0 && k < 100000; ++k) {
    double r = 0;
    const double tau = env->step(action.v, &obs, &r, &terminal);
    ret += discount * r;
    discount *= gamma;
    if (terminal == 0) agent->step(tau, obs, r, &action);
  }
  return {values.maxCoeff(), ret};
}

inline double mean_tail(const Vector& v, Eigen::Index n) {
  n = std::min(n, v.size());
  return n > 0 ? v.tail(n).mean() : kNaN;
}

}  // namespace grl::testing
