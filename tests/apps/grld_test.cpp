// grld, the deployer, run as users run it: exit codes, error lines, options, overrides, inline
// YAML, determinism, Ctrl-C and the learning-curve plot.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "grl/core/text.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

namespace fs = std::filesystem;

// grld started in a scratch directory, so that outputs of configurations with a relative
// `output` do not land in the working directory of the tests.
std::string grld_command() {
  static const std::string dir = temp_dir("grld_cwd");
  return "cd " + shell_quoted(dir) + " && " + binary_path("grld");
}

// Runs grld with the given (already quoted) arguments.
int grld(const std::string& args, std::string* output) {
  return run_command(grld_command() + " " + args, output);
}

const std::string& reference_config() {
  static const std::string path = shell_quoted(source_path("cfg/pendulum/sarsa_tc.yaml"));
  return path;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The data lines of an output file (the header starts with '#'), split into columns.
std::vector<std::vector<std::string>> rows_of(const std::string& file) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : lines_of(read_file(file))) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::vector<std::string> cols;
    for (std::string c; in >> c;) cols.push_back(c);
    rows.push_back(cols);
  }
  return rows;
}

// Writes the reference configuration with one line replaced, for errors at a known line.
std::string config_with(const std::string& dir, const std::string& from, const std::string& to) {
  std::string text = read_file(source_path("cfg/pendulum/sarsa_tc.yaml"));
  const size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  const std::string file = dir + "/config.yaml";
  std::ofstream(file) << text;
  return file;
}

int line_of(const std::string& file, const std::string& text) {
  const std::vector<std::string> lines = lines_of(read_file(file));
  for (size_t i = 0; i < lines.size(); ++i)
    if (contains(lines[i], text)) return static_cast<int>(i + 1);
  return 0;
}

// A configuration error is one line on stderr and exit code 1.
void expect_one_error_line(int status, const std::string& output,
                           std::initializer_list<std::string> parts) {
  EXPECT_EQ(status, 1) << output;
  const std::vector<std::string> lines = lines_of(output);
  ASSERT_EQ(lines.size(), 1u) << output;
  EXPECT_EQ(lines[0].rfind("grld: error: ", 0), 0u) << output;
  for (const std::string& part : parts)
    EXPECT_TRUE(contains(lines[0], part)) << "'" << part << "' missing in: " << output;
}

TEST(Grld, RunWritesTheOutputFileAndTheConfigurationAndExitsZero) {
  const std::string dir = temp_dir("grld_run");
  std::string out;
  const int status = grld(
      reference_config() + " experiment/trials=22 experiment/output=" + shell_quoted(dir + "/out"),
      &out);
  ASSERT_EQ(status, 0) << out;
  // Tests after 10 learning episodes each: two reported episodes, trial numbers 10 and 20.
  const auto rows = rows_of(dir + "/out-0.txt");
  ASSERT_EQ(rows.size(), 2u) << read_file(dir + "/out-0.txt");
  EXPECT_EQ(rows[0][0], "10");
  EXPECT_EQ(rows[1][0], "20");
  EXPECT_EQ(rows[1][1], "2000");  // learning steps: 20 episodes of 100 steps
  EXPECT_GE(rows[0].size(), 6u);
  EXPECT_TRUE(contains(out, "Trial")) << out;  // the header on stdout, with the environment's columns
  EXPECT_TRUE(contains(out, " Learn sim time            Jerk")) << out;
  // The configuration is written next to the output, and is what --print shows.
  const std::string written = read_file(dir + "/out.yaml");
  ASSERT_FALSE(written.empty());
  std::string printed;
  ASSERT_EQ(grld("-q --dry-run --print " + reference_config() +
                     " experiment/trials=22 experiment/output=" + shell_quoted(dir + "/out"),
                 &printed),
            0)
      << printed;
  EXPECT_EQ(printed, written);
  EXPECT_FALSE(fs::exists(dir + "/out-0.txt.part"));
}

TEST(Grld, ConfigurationErrorsAreOneReadableLineAndExitCodeOne) {
  const std::string dir = temp_dir("grld_errors");
  const std::string file = config_with(dir, "alpha: 0.2", "alpah: 0.2");
  const int line = line_of(file, "alpah");
  std::string out;
  int status = grld("--dry-run " + shell_quoted(file), &out);
  expect_one_error_line(
      status, out,
      {file + ":" + std::to_string(line) + ":7: ", "experiment/agent/predictor/alpah: ",
       "unknown parameter 'alpah' for predictor/sarsa",
       "expected one of:", "did you mean 'alpha'?"});

  const std::string typo = config_with(dir, "type: sampler/greedy", "type: sampler/greedyy");
  status = grld("--dry-run " + shell_quoted(typo), &out);
  expect_one_error_line(
      status, out,
      {typo + ":" + std::to_string(line_of(typo, "greedyy")) + ":",
       "experiment/test_agent/policy/sampler: ", "unknown type 'sampler/greedyy'",
       "expected a type starting with 'sampler'", "did you mean 'sampler/greedy'?"});

  status = grld("--dry-run " + reference_config() + " experiment/agent/predictor/alpha=2", &out);
  expect_one_error_line(status, out,
                        {"command line", "experiment/agent/predictor/alpha: ",
                         "expected a number in [0, 1], found 2"});

  status = grld("--dry-run " + reference_config() + " " +
                    shell_quoted("experiment/agent/predictor/gamma={a: 1}"),
                &out);
  expect_one_error_line(status, out,
                        {"experiment/agent/predictor/gamma: ", "expected a number, found a map"});

  status =
      grld("--dry-run " + reference_config() + " " +
               shell_quoted(
                   "experiment/agent/policy/discretizer/min=experiment/environment/task/action_mn"),
           &out);
  expect_one_error_line(status, out,
                        {"experiment/agent/policy/discretizer/min: ",
                         "'experiment/environment/task/action_mn' resolves to nothing",
                         "did you mean 'experiment/environment/task/action_min'?"});

  // Errors while running are reported the same way (here: an output directory that is a file).
  std::ofstream(dir + "/blocker") << "x";
  status = grld(reference_config() +
                    " experiment/trials=1 experiment/output=" + shell_quoted(dir + "/blocker/out"),
                &out);
  EXPECT_NE(status, 0) << out;
  EXPECT_TRUE(contains(out, "grld: error: ")) << out;
  EXPECT_TRUE(contains(out, "blocker")) << out;
}

TEST(Grld, UsageErrorsExitWithOneAndHelpWithZero) {
  std::string out;
  EXPECT_EQ(grld("", &out), 1) << out;
  EXPECT_TRUE(contains(out, "inputs is required")) << out;
  EXPECT_EQ(grld("--no-such-option " + reference_config(), &out), 1) << out;
  EXPECT_EQ(grld("-s -1 " + reference_config(), &out), 1) << out;
  EXPECT_TRUE(contains(out, "--seed: expected a non-negative integer, found '-1'")) << out;
  EXPECT_EQ(grld("--help", &out), 0) << out;
  EXPECT_TRUE(contains(out, "--dry-run")) << out;
}

TEST(Grld, ProgressBarOnlyOnATerminal) {
  std::string out;
  if (run_command("script -qec true /dev/null", &out) != 0)
    GTEST_SKIP() << "no pseudo-terminal (script)";
  const std::string run = grld_command() + " " + reference_config() + " experiment/trials=33";
  ASSERT_EQ(run_command("script -qec " + shell_quoted(run) + " /dev/null", &out), 0) << out;
  EXPECT_TRUE(contains(out, "\r\033[K")) << out;
  EXPECT_TRUE(contains(out, "] episode ")) << out;
  EXPECT_TRUE(contains(out, "/33 |")) << out;           // episode count and limit
  EXPECT_TRUE(contains(out, "| last return ")) << out;  // after the first test episode
  // Plain lines when the output is not a terminal, or with --plain.
  ASSERT_EQ(run_command(run, &out), 0) << out;
  EXPECT_FALSE(contains(out, "\r")) << out;
  EXPECT_FALSE(contains(out, "] episode ")) << out;
  ASSERT_EQ(run_command("script -qec " + shell_quoted(run + " --plain") + " /dev/null", &out), 0)
      << out;
  EXPECT_FALSE(contains(out, "] episode ")) << out;
}

TEST(Grld, MissingFileSuggestsASimilarOne) {
  std::string out;
  const std::string wrong = source_path("cfg/pendulum/sarsa_t.yaml");
  expect_one_error_line(grld(shell_quoted(wrong), &out), out,
                        {"'" + wrong + "' does not exist",
                         "did you mean '" + source_path("cfg/pendulum/sarsa_tc.yaml") + "'?"});
}

TEST(Grld, ConfigurationWithoutExperimentIsAnError) {
  std::string out;
  expect_one_error_line(grld(shell_quoted("expriment: {type: random_generator/uniform}"), &out),
                        out,
                        {"no top-level 'experiment'", "expriment", "did you mean 'expriment'?"});
}

TEST(Grld, DryRunBuildsAndValidatesButRunsNothing) {
  const std::string dir = temp_dir("grld_dry");
  std::string out;
  ASSERT_EQ(
      grld("--dry-run " + reference_config() + " experiment/output=" + shell_quoted(dir + "/out"),
           &out),
      0)
      << out;
  EXPECT_TRUE(contains(out, "configuration is valid")) << out;
  EXPECT_TRUE(fs::is_empty(dir)) << "a dry run wrote files";
  EXPECT_FALSE(contains(out, "Trial")) << out;
}

TEST(Grld, PrintShowsTheResolvedConfigurationWhichReloadsToItself) {
  const std::string dir = temp_dir("grld_print");
  std::string printed;
  ASSERT_EQ(grld("-q --dry-run --print -s 7 " + reference_config(), &printed), 0) << printed;
  EXPECT_TRUE(contains(printed, "seed: 7")) << printed;
  EXPECT_TRUE(contains(printed, "control_step: 0.03")) << printed;
  EXPECT_TRUE(contains(printed, "integration_steps: 5")) << printed;
  EXPECT_TRUE(contains(printed, "min: [-3]")) << printed;      // from the task, by reference
  EXPECT_TRUE(contains(printed, "decay_rate: 1")) << printed;  // a default
  EXPECT_TRUE(contains(printed, "projector: experiment/agent/policy/projector")) << printed;
  std::ofstream(dir + "/printed.yaml") << printed;
  std::string again;
  ASSERT_EQ(grld("-q --dry-run --print " + shell_quoted(dir + "/printed.yaml"), &again), 0)
      << again;
  EXPECT_EQ(again, printed);
  // --seed on the command line wins over the file's seed.
  ASSERT_EQ(grld("-q --dry-run --print --seed 8 " + shell_quoted(dir + "/printed.yaml"), &again),
            0);
  EXPECT_TRUE(contains(again, "seed: 8")) << again;
}

TEST(Grld, FilesInlineYamlAndOverridesMergeInOrder) {
  std::string out;
  ASSERT_EQ(grld("-q --dry-run --print " + reference_config() + " " +
                     shell_quoted("experiment: {trials: 4, agent: {predictor: {gamma: 0.5}}}") +
                     " experiment/agent/predictor/alpha=0.1 experiment/trials=5",
                 &out),
            0)
      << out;
  EXPECT_TRUE(contains(out, "trials: 5")) << out;   // the override after the inline YAML wins
  EXPECT_TRUE(contains(out, "gamma: 0.5")) << out;  // inline YAML merged deeply
  EXPECT_TRUE(contains(out, "alpha: 0.1")) << out;
  EXPECT_TRUE(contains(out, "lambda: 0.65")) << out;  // untouched values stay
}

TEST(Grld, LenientTurnsUnknownParametersIntoWarnings) {
  std::string out;
  const std::string args = reference_config() + " experiment/agent/predictor/old_parameter=1";
  EXPECT_EQ(grld("--dry-run " + args, &out), 1) << out;
  EXPECT_EQ(grld("--dry-run --lenient " + args, &out), 0) << out;
  EXPECT_TRUE(contains(out, "warning")) << out;
  EXPECT_TRUE(contains(out, "experiment/agent/predictor/old_parameter")) << out;
  EXPECT_TRUE(contains(out, "ignored (--lenient)")) << out;
}

// Runs the reference experiment briefly with a seed; returns the output file's rows.
std::vector<std::vector<std::string>> run_seeded(const std::string& name, int seed) {
  const std::string dir = temp_dir(name);
  std::string out;
  EXPECT_EQ(grld("-s " + std::to_string(seed) + " " + reference_config() +
                     " experiment/trials=66 experiment/output=" + shell_quoted(dir + "/out"),
                 &out),
            0)
      << out;
  return rows_of(dir + "/out-0.txt");
}

// Every column except the 6th (wall-clock time).
std::vector<std::vector<std::string>> without_wall_time(
    std::vector<std::vector<std::string>> rows) {
  for (auto& r : rows)
    if (r.size() >= 6) r.erase(r.begin() + 5);
  return rows;
}

TEST(Grld, SameSeedGivesIdenticalOutputAndAnotherSeedDiffers) {
  const auto a = run_seeded("grld_seed_a", 5);
  const auto b = run_seeded("grld_seed_b", 5);
  const auto c = run_seeded("grld_seed_c", 6);
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(without_wall_time(a), without_wall_time(b));
  ASSERT_EQ(c.size(), a.size());
  EXPECT_NE(without_wall_time(c), without_wall_time(a));
}

TEST(Grld, RunAloneEqualsTheSameRunAfterOthers) {
  const std::string dir = temp_dir("grld_runs");
  std::string out;
  ASSERT_EQ(grld("-q -s 3 " + reference_config() +
                     " experiment/trials=33 experiment/runs=2 experiment/output=" +
                     shell_quoted(dir + "/both"),
                 &out),
            0)
      << out;
  ASSERT_EQ(grld("-q -s 3 " + reference_config() +
                     " experiment/trials=33 experiment/run_offset=1 experiment/output=" +
                     shell_quoted(dir + "/alone"),
                 &out),
            0)
      << out;
  const auto first = rows_of(dir + "/both-0.txt"), second = rows_of(dir + "/both-1.txt");
  ASSERT_EQ(second.size(), 3u);
  EXPECT_NE(without_wall_time(first), without_wall_time(second));  // runs differ
  EXPECT_EQ(without_wall_time(rows_of(dir + "/alone-1.txt")), without_wall_time(second));
}

TEST(Grld, InterruptLeavesACompleteOutputFileAndExitCode130) {
  const std::string dir = temp_dir("grld_sigint");
  const std::string part = dir + "/out-0.txt.part";
  // An unlimited run; interrupt it once a few lines have been written.
  const std::string script =
      "cd " + shell_quoted(dir) + " && " + binary_path("grld") + " " + reference_config() +
      " experiment/trials=0 experiment/test_interval=1 experiment/output=" +
      shell_quoted(dir + "/out") +
      " > log 2>&1 & pid=$!; i=0; "
      "while [ $i -lt 1200 ] && ! { [ -f " +
      shell_quoted(part) + " ] && [ $(wc -l < " + shell_quoted(part) +
      ") -ge 5 ]; }; "
      "do sleep 0.05; i=$((i+1)); done; "
      "kill -INT $pid; j=0; while kill -0 $pid 2>/dev/null && [ $j -lt 200 ]; do sleep 0.05; "
      "j=$((j+1)); done; "
      "kill -KILL $pid 2>/dev/null; wait $pid; echo status=$?";
  std::string out;
  run_command(script, &out);
  const std::string log = read_file(dir + "/log");
  EXPECT_TRUE(contains(out, "status=130")) << out << log;
  EXPECT_TRUE(contains(log, "interrupted")) << log;
  EXPECT_FALSE(fs::exists(part)) << "the partial file was left behind";
  const std::string text = read_file(dir + "/out-0.txt");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the last line is cut";
  const auto rows = rows_of(dir + "/out-0.txt");
  ASSERT_GE(rows.size(), 5u);
  for (const auto& r : rows) EXPECT_EQ(r.size(), rows[0].size()) << "a line is incomplete";
}

TEST(Grld, SavedPolicyIsLoadedByLoadFileAndRefusedByAnotherConfiguration) {
  const std::string dir = temp_dir("grld_save_load");
  std::string out;
  // 10 learning episodes, one greedy test; the policy is saved at the end of the run.
  ASSERT_EQ(grld("-q -s 1 " + reference_config() +
                     " experiment/trials=11 experiment/save_every=run experiment/output=" +
                     shell_quoted(dir + "/learned"),
                 &out),
            0)
      << out;
  ASSERT_TRUE(fs::exists(dir + "/learned-run0-_experiment_agent_policy_representation.dat"));
  const auto learned = rows_of(dir + "/learned-0.txt");
  ASSERT_EQ(learned.size(), 1u);
  // A new run (another seed) that loads it and tests at once repeats the greedy test episode.
  ASSERT_EQ(
      grld("-q -s 2 " + reference_config() + " experiment/trials=1 experiment/test_interval=0 " +
               shell_quoted("experiment/load_file=" + dir + "/learned-run$run") +
               " experiment/output=" + shell_quoted(dir + "/loaded"),
           &out),
      0)
      << out;
  const auto loaded = rows_of(dir + "/loaded-0.txt");
  ASSERT_EQ(loaded.size(), 1u);
  EXPECT_EQ(loaded[0][2], learned[0][2]) << "episode reward differs";
  // Another representation size refuses the file.
  const int status =
      grld("-q " + reference_config() +
               " experiment/trials=1 experiment/agent/policy/representation/memory=1000 " +
               shell_quoted("experiment/load_file=" + dir + "/learned-run$run"),
           &out);
  expect_one_error_line(
      status, out,
      {"experiment/agent/policy/representation: ",
       "learned-run0-_experiment_agent_policy_representation.dat", "from another configuration"});
}

// The plot: rows between the title and the axis, as (label, row text).
struct Plot {
  std::vector<std::pair<std::string, std::string>> rows;
  std::string axis, labels;
};

Plot parse_plot(const std::string& out) {
  Plot plot;
  const std::vector<std::string> lines = lines_of(out);
  size_t i = 0;
  while (i < lines.size() && !contains(lines[i], "Learning curve")) ++i;
  for (++i; i < lines.size(); ++i) {
    const size_t bar = lines[i].find(" |");
    if (bar == std::string::npos) break;
    plot.rows.emplace_back(text::trim(lines[i].substr(0, bar)), lines[i].substr(bar + 2));
  }
  if (i < lines.size()) plot.axis = lines[i];
  if (i + 1 < lines.size()) plot.labels = lines[i + 1];
  return plot;
}

TEST(Grld, LearningCurvePlotHasOneStarPerColumnAtItsLevel) {
  const std::string dir = temp_dir("grld_plot");
  std::string out;
  ASSERT_EQ(grld(reference_config() +
                     " experiment/trials=30 experiment/test_interval=-1 experiment/output=" +
                     shell_quoted(dir + "/out"),
                 &out),
            0)
      << out;
  const auto rows = rows_of(dir + "/out-0.txt");
  ASSERT_EQ(rows.size(), 30u);
  std::vector<double> returns;
  for (const auto& r : rows) returns.push_back(std::stod(r[2]));
  const double lo = *std::min_element(returns.begin(), returns.end());
  const double hi = *std::max_element(returns.begin(), returns.end());

  const Plot plot = parse_plot(out);
  ASSERT_EQ(plot.rows.size(), 10u) << out;
  EXPECT_EQ(plot.rows.front().first, text::format_fixed(hi, 1)) << out;
  EXPECT_EQ(plot.rows.back().first, text::format_fixed(lo, 1)) << out;
  for (size_t r = 1; r + 1 < plot.rows.size(); ++r) EXPECT_EQ(plot.rows[r].first, "") << out;
  for (size_t c = 0; c < returns.size(); ++c) {
    int stars = 0, level = -1;
    for (size_t r = 0; r < plot.rows.size(); ++r) {
      const std::string& row = plot.rows[r].second;
      if (c < row.size() && row[c] == '*') {
        ++stars;
        level = static_cast<int>(plot.rows.size() - 1 - r);
      }
    }
    EXPECT_EQ(stars, 1) << "column " << c << "\n" << out;
    EXPECT_EQ(level, std::lround((returns[c] - lo) / (hi - lo) * 9)) << "column " << c << "\n"
                                                                     << out;
  }
  for (const auto& [label, row] : plot.rows) {
    EXPECT_LE(row.size(), returns.size());
    EXPECT_EQ(row.find_first_not_of(" *"), std::string::npos) << row;
  }
  // Axis: first and last trial number.
  EXPECT_TRUE(contains(plot.axis, "+" + std::string(30, '-'))) << out;
  std::istringstream labels(plot.labels);
  std::string first, last;
  labels >> first >> last;
  EXPECT_EQ(first, rows.front()[0]) << plot.labels;
  EXPECT_EQ(last, rows.back()[0]) << plot.labels;
}

TEST(Grld, LearningCurvePlotStaysSmallForLongRuns) {
  const std::string dir = temp_dir("grld_plot_long");
  std::string out;
  ASSERT_EQ(grld(reference_config() + " experiment/trials=150 experiment/test_interval=-1", &out),
            0)
      << out;
  const Plot plot = parse_plot(out);
  ASSERT_EQ(plot.rows.size(), 10u) << out;
  for (const auto& [label, row] : plot.rows) EXPECT_LE(row.size(), 60u);
  EXPECT_TRUE(contains(plot.axis, "+" + std::string(60, '-'))) << out;
  EXPECT_FALSE(contains(plot.axis, std::string(61, '-'))) << out;
  EXPECT_TRUE(contains(plot.labels, "149")) << plot.labels;
}

}  // namespace
}  // namespace grl::testing
