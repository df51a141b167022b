#pragma once

#include <functional>
#include <string>
#include <vector>

#include "grl/core/configurable.h"

namespace grl {

class Experiment : public Configurable {
 public:
  // Runs the experiment; returns the learning curve of the last run (one value per reported
  // episode).
  virtual Vector run() = 0;
};

// Progress of a running experiment, published after every episode so that front ends (grld's
// progress bar, the configurator, the bindings) can follow it.
struct Progress {
  std::string path;  // experiment path (plus identity for parallel instances)
  int64_t run = 0, runs = 1;           // run index within this experiment, number of runs
  int64_t episode = 0, episodes = 0;   // episodes done in this run, limit (0 = none)
  int64_t steps = 0, steps_limit = 0;  // learning steps done in this run, limit (0 = none)
  bool test = false;                   // the episode was a test episode
  bool reported = false;               // the episode produced an output line
  double reward = 0;                   // the episode's (average) reward
  double last_reported = kNaN;         // reward of the last reported episode
  std::string line;                    // the output line, if reported
  int64_t trial = -1;                  // its first column (the trial number), if reported
  std::vector<std::string> columns;    // names of the line's columns
};

// The header of an experiment's output lines: the column names right-aligned in 15 characters
// (the values' width), separated by a space. With `comment`, the line starts with '#' in place
// of the first name's padding, so that readers of the data file skip it.
std::string column_header(const std::vector<std::string>& names, bool comment);

using ProgressListener = std::function<void(const Progress&)>;
// Installs the listener (nullptr removes it). Calls are serialised.
void set_progress_listener(ProgressListener listener);
void publish_progress(const Progress& progress);

}  // namespace grl
