// grld: the deployer. Builds the configuration from YAML files, inline YAML and path=value
// overrides, then runs the top-level `experiment`.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

#include "grl/core/log.h"
#include "grl/core/stop.h"
#include "grl/core/text.h"
#include "grl/core/tree.h"
#include "grl/experiments/experiment.h"

namespace {

using Clock = std::chrono::steady_clock;

void on_signal(int sig) {
  if (grl::stop_requested()) {
    // Second interrupt: give up at once.
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  grl::request_stop();
}

std::string human(double x) {
  char buf[32];
  if (x >= 1e6) {
    std::snprintf(buf, sizeof(buf), "%.2fM", x / 1e6);
  } else if (x >= 1e3) {
    std::snprintf(buf, sizeof(buf), "%.1fk", x / 1e3);
  } else {
    std::snprintf(buf, sizeof(buf), "%.0f", x);
  }
  return buf;
}

// Shows reported lines on stdout and, on a terminal, a one-line progress bar on stderr.
class ProgressDisplay {
 public:
  ProgressDisplay(bool bar, bool quiet) : bar_(bar), quiet_(quiet), start_(Clock::now()) {}

  void operator()(const grl::Progress& p) {
    if (p.reported) {
      // The trial number is the first column of the output line (config facts 4.1).
      if (p.run != run_) {
        run_ = p.run;
        trials_.clear();
      }
      int64_t trial = p.trial;
      if (trial < 0) {  // an experiment that does not say: read it from the line
        trial = static_cast<int64_t>(trials_.size());
        std::istringstream(p.line) >> trial;
      }
      trials_.push_back(trial);
    }
    if (p.reported && !quiet_) {
      clear_bar();
      // The experiment's column names, again whenever they change (experiment/multi interleaves
      // the lines of different experiments).
      if (!p.columns.empty() && p.columns != header_) {
        std::cout << grl::column_header(p.columns, false) << '\n';
        header_ = p.columns;
      }
      std::cout << p.line << '\n';
      std::cout.flush();
      drawn_ = false;
    }
    if (!bar_) return;
    const auto now = Clock::now();
    if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100) && !p.reported) return;
    last_draw_ = now;
    draw(p, now);
  }

  void finish() { clear_bar(); }
  // Trial numbers of the reported episodes of the last run.
  const std::vector<int64_t>& trials() const { return trials_; }

 private:
  void draw(const grl::Progress& p, Clock::time_point now) {
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    double fraction = -1;
    if (p.episodes > 0) fraction = static_cast<double>(p.episode) / static_cast<double>(p.episodes);
    if (p.steps_limit > 0) {
      const double f = static_cast<double>(p.steps) / static_cast<double>(p.steps_limit);
      fraction = std::max(fraction, f);
    }
    std::ostringstream os;
    os << "\r\033[K";
    if (p.runs > 1) os << "run " << (p.run + 1) << "/" << p.runs << " ";
    if (fraction >= 0) {
      const int width = 24;
      const int filled = static_cast<int>(std::min(1.0, fraction) * width);
      os << '[' << std::string(filled, '#') << std::string(width - filled, '.') << "] ";
    }
    os << "episode " << p.episode;
    if (p.episodes > 0) os << "/" << p.episodes;
    os << " | " << human(static_cast<double>(p.steps)) << " steps";
    if (!std::isnan(p.last_reported)) os << " | last return " << grl::text::format_fixed(p.last_reported, 1);
    if (elapsed > 0) os << " | " << human(static_cast<double>(p.steps) / elapsed) << " steps/s";
    std::cerr << os.str() << std::flush;
    drawn_ = true;
  }

  void clear_bar() {
    if (bar_ && drawn_) std::cerr << "\r\033[K" << std::flush;
    drawn_ = false;
  }

  bool bar_, quiet_;
  std::vector<std::string> header_;
  bool drawn_ = false;
  int64_t run_ = -1;
  std::vector<int64_t> trials_;
  Clock::time_point start_, last_draw_;
};

// A small line plot of the learning curve: one '*' per column at the level of its return (the mean
// of its episodes when there are more episodes than columns), the lowest and highest return on the
// vertical axis and the first and last trial number on the horizontal one.
void plot_curve(const grl::Vector& curve, const std::vector<int64_t>& trials, std::ostream& os) {
  const size_t n = static_cast<size_t>(curve.size());
  if (n < 2) return;
  const size_t width = std::min<size_t>(60, n);
  const int height = 10;
  std::vector<double> cols(width);
  for (size_t c = 0; c < width; ++c) {
    const size_t a = c * n / width, b = std::max(a + 1, (c + 1) * n / width);
    cols[c] = curve.segment(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b - a)).mean();
  }
  const double lo = *std::min_element(cols.begin(), cols.end());
  const double hi = *std::max_element(cols.begin(), cols.end());
  const std::string top = grl::text::format_fixed(hi, 1), bottom = grl::text::format_fixed(lo, 1);
  const int label = static_cast<int>(std::max(top.size(), bottom.size()));
  os << "\nLearning curve (return of the " << n << " reported episodes):\n";
  for (int r = height - 1; r >= 0; --r) {
    std::string row;
    for (size_t c = 0; c < width; ++c) {
      const long level = hi > lo ? std::lround((cols[c] - lo) / (hi - lo) * (height - 1)) : 0;
      row += level == r ? '*' : ' ';
    }
    row.erase(row.find_last_not_of(' ') + 1);
    os << std::setw(label) << (r == height - 1 ? top : r == 0 ? bottom : "") << " |" << row << '\n';
  }
  os << std::string(static_cast<size_t>(label), ' ') << " +" << std::string(width, '-') << '\n';
  const bool known = trials.size() == n;
  const std::string first = std::to_string(known ? trials.front() : 1);
  const std::string last = std::to_string(known ? trials.back() : static_cast<int64_t>(n));
  const size_t gap = width > first.size() + last.size() ? width - first.size() - last.size() : 1;
  os << std::string(static_cast<size_t>(label) + 2, ' ') << first << std::string(gap, ' ') << last
     << "  (trial)\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "grld: build a GRL configuration and run its experiment.\n"
      "Arguments are YAML files, inline YAML ('experiment: {runs: 2}') and overrides "
      "(experiment/agent/predictor/alpha=0.1), merged in order: later ones win."};
  std::vector<std::string> inputs;
  int64_t seed = -1;
  int verbose = 0;
  bool quiet = false, dry_run = false, print = false, lenient = false, plain = false;
  app.add_option("inputs", inputs, "Configuration files, inline YAML, or path=value overrides")
      ->required();
  app.add_option("-s,--seed", seed, "Random seed (default: the configuration's 'seed', else 0)")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            const bool digits = !value.empty() && value.size() <= 18 &&
                                value.find_first_not_of("0123456789") == std::string::npos;
            return digits ? "" : "expected a non-negative integer, found '" + value + "'";
          },
          "SEED"));
  app.add_flag("-v,--verbose", verbose, "More log output (repeatable)");
  app.add_flag("-q,--quiet", quiet, "Print only warnings and errors (no episode lines, no plot)");
  app.add_flag("--dry-run", dry_run, "Build and validate the configuration, run nothing");
  app.add_flag("--print", print, "Print the resolved configuration as YAML");
  app.add_flag("--lenient", lenient, "Unknown parameters are warnings instead of errors");
  app.add_flag("--plain", plain, "No progress bar, even on a terminal");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Usage errors exit with 1 like configuration errors; --help and --version with 0.
    return app.exit(e) == 0 ? 0 : 1;
  }
  grl::log::set_level(quiet ? grl::log::kWarning : grl::log::kInfo + verbose);

  grl::ConfigTree::Options options;
  options.lenient = lenient;
  if (seed >= 0) {
    options.seed = static_cast<uint64_t>(seed);
    options.seed_given = true;
  }
  grl::ConfigTree tree(options);
  grl::Experiment* experiment = nullptr;
  try {
    for (const std::string& input : inputs) tree.load_argument(input);
    tree.instantiate();
    if (print) std::cout << tree.dump();
    if (!tree.has("experiment")) {
      const auto keys = tree.top_level_keys();
      throw grl::ConfigError("the configuration has no top-level 'experiment' (top-level keys: " +
                                 grl::text::join(keys, ", ") + ")",
                             "", {}, grl::text::did_you_mean("experiment", keys));
    }
    experiment = tree.get<grl::Experiment>("experiment");
    if (experiment == nullptr) {
      throw grl::ConfigError("'experiment' must be an object whose type starts with 'experiment/'",
                             "experiment");
    }
  } catch (const grl::ConfigError& e) {
    std::cerr << "grld: error: " << e.what() << std::endl;
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "grld: error: " << e.what() << std::endl;
    return 1;
  }
  if (dry_run) {
    if (!quiet) std::cerr << "grld: configuration is valid (seed " << tree.seed() << ")" << std::endl;
    return 0;
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  ProgressDisplay display(isatty(STDERR_FILENO) && !plain && !quiet, quiet);
  grl::set_progress_listener([&display](const grl::Progress& p) { display(p); });
  int status = 0;
  grl::Vector curve;
  // Errors while running (a diverging value, a failing write, a bad save file) name the
  // configuration files they happened with, as load-time errors do.
  std::vector<std::string> files;
  for (const std::string& input : inputs)
    if (access(input.c_str(), F_OK) == 0) files.push_back(input);
  const std::string where = files.empty() ? "" : grl::text::join(files, " + ") + ": ";
  try {
    curve = experiment->run();
  } catch (const grl::ConfigError& e) {
    display.finish();
    std::cerr << "grld: error: " << (e.location().known() ? "" : where) << e.what() << std::endl;
    status = 1;
  } catch (const std::exception& e) {
    display.finish();
    std::cerr << "grld: error: " << where << e.what() << std::endl;
    status = 2;
  }
  display.finish();
  grl::set_progress_listener(nullptr);
  if (status == 0 && !quiet) plot_curve(curve, display.trials(), std::cout);
  if (grl::stop_requested()) {
    std::cerr << "grld: interrupted; output files are complete up to the last finished episode"
              << std::endl;
    return status ? status : 130;
  }
  return status;
}
