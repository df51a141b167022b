// Runs a sample configuration (cfg/<task>/<algo>.yaml) with a fixed seed and overrides, and
// returns its learning curve (the reported episode returns of the last run).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "grl/core/tree.h"
#include "grl/experiments/experiment.h"
#include "support/test_util.h"

namespace grl::testing {

inline Vector run_sample(const std::string& cfg, uint64_t seed,
                         const std::vector<std::pair<std::string, std::string>>& overrides) {
  ConfigTree::Options options;
  options.seed = seed;
  options.seed_given = true;
  ConfigTree tree(options);
  tree.load_file(source_path(cfg));
  tree.override_value("experiment/output", "\"\"");
  for (const auto& [path, value] : overrides) tree.override_value(path, value);
  tree.instantiate();
  auto* experiment = tree.get<Experiment>("experiment");
  EXPECT_NE(experiment, nullptr);
  if (experiment == nullptr) return Vector();
  return experiment->run();
}

inline double mean_tail(const Vector& v, Eigen::Index n) {
  n = std::min(n, v.size());
  return n > 0 ? v.tail(n).mean() : kNaN;
}

}  // namespace grl::testing
