// Parameter studies: a sweep file (YAML) expanded into points and runs.
//
//   base: ../pendulum/sarsa_tc.yaml          # one file or a list, relative to the sweep file
//   set: {experiment/trials: 200}            # overrides applied to every run
//   parameters:                              # varied, by configuration path
//     experiment/agent/predictor/alpha: {log: [0.01, 1, 5]}
//     experiment/agent/predictor/lambda: [0.5, 0.8]
//   runs: 3                                  # runs (seeds) per point
//   results: results/pendulum_alpha          # relative to the working directory
//   metric: final                            # final | auc
//
// Every point has a stable id (a hash of its parameter values) and every run a stable id and seed
// derived from the point and the run index, so that the expansion, and with it every result, is
// the same whichever executor runs it and however often the sweep is restarted.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace grl::sweep {

using Override = std::pair<std::string, std::string>;  // configuration path, YAML value

// One varied parameter and the values it takes (YAML text, as for grld's path=value).
struct Parameter {
  std::string path;
  std::vector<std::string> values;  // grid values (empty for random parameters)
  // Random draws: kind is "uniform", "log_uniform", "integer" or "choice".
  std::string random;
  double low = 0, high = 0;
  std::vector<std::string> choices;
};

struct Point {
  size_t index = 0;
  std::string id;                   // 12 hex digits, a hash of the sorted overrides
  std::vector<Override> overrides;  // in the order of the sweep file's parameters
};

struct Run {
  size_t index = 0;  // position in the expansion (points in order, runs within a point)
  size_t point = 0;  // index into Sweep::points
  int64_t replicate = 0;
  std::string id;  // "<point id>-<replicate>"
  uint64_t seed = 0;
  std::string dir;  // results/runs/<point id>/<replicate>
};

struct Sweep {
  std::string file;               // the sweep file (absolute)
  std::string name;               // its stem
  std::vector<std::string> base;  // base configuration files (absolute)
  std::vector<Override> set;      // fixed overrides
  std::vector<Parameter> parameters;
  int64_t runs = 1;
  int64_t samples = 0;            // joint random draws (required with random parameters)
  uint64_t seed = 0;              // drives random draws and the derived run seeds
  std::string seeds = "derived";  // derived | common (run k of every point uses seed + k)
  std::string results;            // results directory (absolute)
  std::string metric = "final";   // final | auc
  double fraction = 0.1;          // final: mean over this last fraction of reported episodes
  std::string goal = "max";       // max | min: which point is best
  std::string output = "experiment/output";  // the parameter naming the experiment's output base

  std::vector<Point> points;
  std::vector<Run> expanded;

  // The overrides of a run, in order: set, then the point's parameters, then the output.
  std::vector<Override> overrides(const Run& run) const;
  const Run* find_run(const std::string& id) const;
};

// Reads and expands a sweep file. `results` (if not empty) replaces the file's results directory.
// Throws ConfigError naming the file and key on bad input.
Sweep load(const std::string& file, const std::string& results = "");

// FNV-1a, 64 bit: a hash that is the same on every platform and in every build.
uint64_t fnv1a(const std::string& text);
// Formats a generated number for a configuration (12 significant digits, integers without a dot).
std::string format_number(double x);

}  // namespace grl::sweep
