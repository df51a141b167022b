// grls, the sweep runner: expansion of sweep files (values, ids, seeds, errors), the statistics of
// the summary, and whole sweeps run locally, resumed after a kill, with a failing point, on a
// throwaway single-node Slurm cluster and on OpenMPI - all giving the same summary.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "grl/core/errors.h"
#include "grl/core/text.h"
#include "run.h"
#include "summary.h"
#include "support/test_util.h"
#include "sweep.h"

namespace grl::testing {
namespace {

namespace fs = std::filesystem;
using sweep::Sweep;

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// A tiny study of the reference pendulum configuration: 2 x 2 points, 2 runs each, 33 episodes
// per run (3 of them test episodes), a small tile-coding memory.
std::string tiny_sweep(const std::string& dir, int trials = 33) {
  return write(dir, "tiny.yaml",
               "base: " + source_path("cfg/pendulum/sarsa_tc.yaml") +
                   "\n"
                   "set:\n"
                   "  experiment/trials: " +
                   std::to_string(trials) +
                   "\n"
                   "  experiment/agent/policy/projector/memory: 65536\n"
                   "parameters:\n"
                   "  experiment/agent/predictor/alpha: [0.1, 0.3]\n"
                   "  experiment/agent/predictor/lambda: {linear: [0.5, 0.7, 2]}\n"
                   "runs: 2\n"
                   "results: " +
                   dir + "/results\n");
}

std::string grls(const std::string& args, int* status = nullptr) {
  std::string out;
  const int rc = run_command(binary_path("grls") + " " + args, &out);
  if (status) *status = rc;
  return out;
}

// --- expansion -------------------------------------------------------------------------------

TEST(GrlsExpansion, ValuesOfListsRangesAndLogRangesInGridOrder) {
  const std::string dir = temp_dir("grls_expand");
  const std::string file =
      write(dir, "s.yaml",
            "base: " + source_path("cfg/pendulum/sarsa_tc.yaml") +
                "\nparameters:\n"
                "  experiment/agent/predictor/alpha: {log: [0.01, 1, 3]}\n"
                "  experiment/agent/predictor/gamma: {range: [0.1, 0.5, 0.2]}\n"
                "  experiment/agent/policy/sampler/epsilon: [[0.05], [0.1]]\n"
                "runs: 3\nresults: r\n");
  const Sweep s = sweep::load(file);
  ASSERT_EQ(s.points.size(), 18u);
  ASSERT_EQ(s.expanded.size(), 54u);
  // First parameter outermost: alpha 0.01, 0.1, 1 (log-spaced), gamma 0.1, 0.3, 0.5 (step 0.2).
  const std::vector<std::string> alphas = {"0.01", "0.1", "1"}, gammas = {"0.1", "0.3", "0.5"};
  for (size_t i = 0; i < 18; ++i) {
    ASSERT_EQ(s.points[i].overrides.size(), 3u);
    EXPECT_EQ(s.points[i].overrides[0].second, alphas[i / 6]);
    EXPECT_EQ(s.points[i].overrides[1].second, gammas[(i / 2) % 3]);
    EXPECT_EQ(s.points[i].overrides[2].second, i % 2 ? "[0.1]" : "[0.05]");
  }
  std::set<std::string> ids;
  std::set<uint64_t> seeds;
  for (const auto& r : s.expanded) {
    ids.insert(r.id);
    seeds.insert(r.seed);
    EXPECT_EQ(r.id, s.points[r.point].id + "-" + std::to_string(r.replicate));
    EXPECT_EQ(r.dir,
              s.results + "/runs/" + s.points[r.point].id + "/" + std::to_string(r.replicate));
  }
  EXPECT_EQ(ids.size(), 54u);
  EXPECT_EQ(seeds.size(), 54u);
  EXPECT_EQ(s.results, fs::absolute("r").lexically_normal().string());
}

TEST(GrlsExpansion, TheSampleSweepFileExpandsToItsTenPoints) {
  const Sweep s = sweep::load(source_path("cfg/sweeps/pendulum_alpha.yaml"));
  EXPECT_EQ(s.base, std::vector<std::string>{source_path("cfg/pendulum/sarsa_tc.yaml")});
  ASSERT_EQ(s.points.size(), 10u);
  EXPECT_EQ(s.expanded.size(), 50u);
  // Five log-spaced learning rates from 0.02 to 0.5: ratio 25^(1/4) = sqrt(5).
  const double expected[] = {0.02, 0.02 * std::sqrt(5.0), 0.1, 0.1 * std::sqrt(5.0), 0.5};
  for (size_t i = 0; i < 10; ++i) {
    double alpha;
    ASSERT_TRUE(text::parse_double(s.points[i].overrides[0].second, &alpha));
    EXPECT_NEAR(alpha, expected[i / 2], 1e-12);
    EXPECT_EQ(s.points[i].overrides[1].second, i % 2 ? "0.9" : "0.65");
  }
  EXPECT_EQ(s.points[4].overrides[0].second, "0.1");
  EXPECT_EQ(s.points[8].overrides[0].second, "0.5");
  EXPECT_EQ(s.set, (std::vector<sweep::Override>{{"experiment/trials", "1100"}}));
}

TEST(GrlsExpansion, IdsAndSeedsDependOnThePointNotOnTheOrder) {
  const std::string dir = temp_dir("grls_stable");
  const std::string base = "base: " + source_path("cfg/pendulum/sarsa_tc.yaml") + "\n";
  const Sweep a = sweep::load(write(dir, "a.yaml",
                                    base + "parameters:\n"
                                           "  experiment/agent/predictor/alpha: [0.1, 0.2]\n"
                                           "  experiment/agent/predictor/lambda: [0.5]\n"
                                           "runs: 2\nresults: r\n"));
  const Sweep b = sweep::load(write(dir, "b.yaml",
                                    base + "parameters:\n"
                                           "  experiment/agent/predictor/lambda: [0.5, 0.9]\n"
                                           "  experiment/agent/predictor/alpha: [0.3, 0.2]\n"
                                           "runs: 3\nresults: r\n"));
  // alpha=0.2, lambda=0.5 is point 1 of a and point 1 of b: same id, same seeds for runs 0, 1.
  ASSERT_EQ(a.points[1].overrides[0].second, "0.2");
  ASSERT_EQ(b.points[1].overrides[1].second, "0.2");
  ASSERT_EQ(b.points[1].overrides[0].second, "0.5");
  EXPECT_EQ(a.points[1].id, b.points[1].id);
  EXPECT_NE(a.points[0].id, a.points[1].id);
  EXPECT_EQ(a.expanded[2].seed, b.expanded[3].seed);
  EXPECT_EQ(a.expanded[3].seed, b.expanded[4].seed);
  EXPECT_NE(a.expanded[2].seed, a.expanded[3].seed);
  // The sweep seed changes every derived seed; common seeds are seed + run index.
  const Sweep c = sweep::load(write(dir, "c.yaml",
                                    base + "parameters:\n"
                                           "  experiment/agent/predictor/alpha: [0.1, 0.2]\n"
                                           "runs: 2\nseed: 7\nresults: r\n"));
  EXPECT_NE(c.expanded[0].seed, a.expanded[0].seed);
  const Sweep d = sweep::load(write(dir, "d.yaml",
                                    base + "parameters:\n"
                                           "  experiment/agent/predictor/alpha: [0.1, 0.2]\n"
                                           "runs: 2\nseed: 7\nseeds: common\nresults: r\n"));
  EXPECT_EQ(d.expanded[0].seed, 7u);
  EXPECT_EQ(d.expanded[1].seed, 8u);
  EXPECT_EQ(d.expanded[2].seed, 7u);
  EXPECT_EQ(d.expanded[3].seed, 8u);
}

TEST(GrlsExpansion, RandomDrawsAreSeededBoundedAndCrossedWithTheGrid) {
  const std::string dir = temp_dir("grls_random");
  auto file = [&](int seed) {
    return write(dir, "r" + std::to_string(seed) + ".yaml",
                 "base: " + source_path("cfg/pendulum/sarsa_tc.yaml") +
                     "\nparameters:\n"
                     "  experiment/agent/predictor/gamma: [0.9, 0.99]\n"
                     "  experiment/agent/predictor/alpha: {log_uniform: [0.001, 1]}\n"
                     "  experiment/agent/predictor/lambda: {uniform: [0.2, 0.4]}\n"
                     "  experiment/agent/policy/projector/tilings: {integer: [4, 6]}\n"
                     "  experiment/agent/policy/sampler/type: {choice: [sampler/epsilon_greedy, "
                     "sampler/greedy]}\n"
                     "samples: 20\nseed: " +
                     std::to_string(seed) + "\nresults: r\n");
  };
  const Sweep a = sweep::load(file(1)), a2 = sweep::load(file(1)), b = sweep::load(file(2));
  ASSERT_EQ(a.points.size(), 40u);
  std::set<std::string> tilings, types;
  for (size_t i = 0; i < a.points.size(); ++i) {
    const auto& o = a.points[i].overrides;
    ASSERT_EQ(o.size(), 5u);
    EXPECT_EQ(o[0].second, i < 20 ? "0.9" : "0.99");
    double alpha, lambda;
    ASSERT_TRUE(text::parse_double(o[1].second, &alpha));
    ASSERT_TRUE(text::parse_double(o[2].second, &lambda));
    EXPECT_GE(alpha, 0.001);
    EXPECT_LE(alpha, 1);
    EXPECT_GE(lambda, 0.2);
    EXPECT_LE(lambda, 0.4);
    tilings.insert(o[3].second);
    types.insert(o[4].second);
    // The same 20 draws for both gamma values.
    if (i >= 20) {
      EXPECT_EQ(o[1].second, a.points[i - 20].overrides[1].second);
    }
    EXPECT_EQ(o, a2.points[i].overrides);
  }
  EXPECT_EQ(tilings, (std::set<std::string>{"4", "5", "6"}));
  EXPECT_EQ(types.size(), 2u);
  EXPECT_NE(a.points[0].overrides[1].second, b.points[0].overrides[1].second);
}

TEST(GrlsExpansion, ErrorsNameTheFileTheKeyAndWhatWasFound) {
  const std::string dir = temp_dir("grls_errors");
  const std::string base = "base: " + source_path("cfg/pendulum/sarsa_tc.yaml") + "\n";
  auto error = [&](const std::string& text) {
    const std::string f = write(dir, "e.yaml", text);
    try {
      sweep::load(f);
    } catch (const ConfigError& e) {
      EXPECT_TRUE(contains(e.what(), f)) << e.what();
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_TRUE(contains(error(base + "run: 3\nresults: r\n"), "did you mean 'runs'"));
  EXPECT_TRUE(
      contains(error(base + "parameters:\n  experiment/agnt/predictor/alpha: [1]\nresults: r\n"),
               "did you mean 'agent'"));
  EXPECT_TRUE(
      contains(error(base + "parameters:\n  experiment/agent/predictor/alpha: {logs: [1, 2, 3]}\n"
                            "results: r\n"),
               "found 'logs' (did you mean 'log'?)"));
  EXPECT_TRUE(
      contains(error(base + "parameters:\n  experiment/agent/predictor/alpha: {log: [0, 1, 3]}\n"
                            "results: r\n"),
               "positive bounds"));
  EXPECT_TRUE(
      contains(error(base + "parameters:\n  experiment/agent/predictor/alpha: {uniform: [0, 1]}\n"
                            "results: r\n"),
               "samples"));
  EXPECT_TRUE(contains(error("base: nowhere.yaml\nresults: r\n"), "nowhere.yaml"));
  EXPECT_TRUE(contains(error(base + "runs: 0\nresults: r\n"), "found the value '0'"));
  EXPECT_TRUE(contains(error(base + "metric: best\nresults: r\n"), "expected one of final, auc"));
}

// --- statistics ------------------------------------------------------------------------------

TEST(GrlsStats, MeanStandardErrorAndStudentInterval) {
  const sweep::Stats s = sweep::stats_of({1, 2, 3});
  EXPECT_EQ(s.n, 3u);
  EXPECT_DOUBLE_EQ(s.mean, 2);
  // sd = 1, se = 1/sqrt(3), t(0.975, 2) = 4.3027.
  EXPECT_NEAR(s.se, 0.5773502692, 1e-9);
  EXPECT_NEAR(s.ci_high - s.mean, 4.302652730 * 0.5773502692, 1e-8);
  EXPECT_NEAR(s.mean - s.ci_low, s.ci_high - s.mean, 1e-12);
  EXPECT_TRUE(std::isnan(sweep::stats_of({5}).se));
  EXPECT_DOUBLE_EQ(sweep::stats_of({5}).mean, 5);
  EXPECT_NEAR(sweep::t975(1), 12.7062, 1e-4);
  EXPECT_NEAR(sweep::t975(10), 2.2281, 1e-4);
  // The series beyond the table joins it and tends to the normal quantile.
  EXPECT_NEAR(sweep::t975(31), 2.0395, 1e-4);
  EXPECT_NEAR(sweep::t975(120), 1.9799, 1e-4);
  EXPECT_NEAR(sweep::t975(1000000), 1.959964, 1e-5);
}

TEST(GrlsStats, FinalAndAreaMetricsOfACurve) {
  const std::vector<double> curve = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  sweep::Metrics m = sweep::metrics_of_curve(curve, 0.1);
  EXPECT_EQ(m.episodes, 10u);
  EXPECT_DOUBLE_EQ(m.final, 10);
  EXPECT_DOUBLE_EQ(m.auc, 5.5);
  EXPECT_DOUBLE_EQ(sweep::metrics_of_curve(curve, 0.25).final, 9);  // last ceil(2.5) = 3
  EXPECT_DOUBLE_EQ(sweep::metrics_of_curve({4, 6}, 0.1).final, 6);  // at least one episode
  EXPECT_DOUBLE_EQ(sweep::metrics_of_curve(curve, 1).final, 5.5);
}

// --- whole sweeps ----------------------------------------------------------------------------

std::vector<std::string> rows(const std::string& csv) {
  std::vector<std::string> out;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

double field(const std::string& row, size_t i) {
  const auto f = text::split(row, ',');
  double d = NAN;
  if (i < f.size()) text::parse_double(f[i], &d);
  return d;
}

// The returns in the 3rd column of an output file.
std::vector<double> returns_of(const std::string& file) {
  std::vector<double> out;
  std::istringstream in(read_file(file));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream cols(line);
    std::string a, b;
    double r;
    cols >> a >> b >> r;
    out.push_back(r);
  }
  return out;
}

TEST(GrlsLocal, RunsEveryPointAndSummarizesIndependentlyCheckedResults) {
  const std::string dir = temp_dir("grls_local");
  const std::string file = tiny_sweep(dir);
  int rc;
  const std::string out = grls("-j 2 --plain " + shell_quoted(file), &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_TRUE(contains(out, "Best point: **")) << out;
  const Sweep s = sweep::load(file);
  const auto lines = rows(read_file(dir + "/results/summary.csv"));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0],
            "point,experiment/agent/predictor/alpha,experiment/agent/predictor/lambda,runs,"
            "completed,failed,final_mean,final_se,final_ci95_low,final_ci95_high,auc_mean,auc_se,"
            "auc_ci95_low,auc_ci95_high,best");
  double best = -INFINITY;
  int best_row = -1;
  for (size_t p = 0; p < 4; ++p) {
    const std::string& row = lines[p + 1];
    EXPECT_TRUE(text::starts_with(row, s.points[p].id + "," + s.points[p].overrides[0].second +
                                           "," + s.points[p].overrides[1].second + ",2,2,0,"))
        << row;
    // Recompute the metrics from the experiment's own output files: 3 test episodes per run, so
    // `final` is the last test return and `auc` the mean of the three.
    double finals = 0, aucs = 0;
    for (int k = 0; k < 2; ++k) {
      const auto r = returns_of(s.points[p].id.size() ? dir + "/results/runs/" + s.points[p].id +
                                                            "/" + std::to_string(k) + "/out-0.txt"
                                                      : "");
      ASSERT_EQ(r.size(), 3u);
      finals += r[2] / 2;
      aucs += (r[0] + r[1] + r[2]) / 3 / 2;
    }
    EXPECT_NEAR(field(row, 6), finals, 1e-6 * std::abs(finals));
    EXPECT_NEAR(field(row, 10), aucs, 1e-6 * std::abs(aucs));
    if (field(row, 6) > best) {
      best = field(row, 6);
      best_row = static_cast<int>(p);
    }
  }
  EXPECT_EQ(field(lines[static_cast<size_t>(best_row) + 1], 14), 1);

  // A run's output is the output of grld itself with the run's seed and overrides.
  const sweep::Run& run = s.expanded[5];
  std::string cmd = binary_path("grld") + " -q -s " + std::to_string(run.seed);
  for (const auto& b : s.base) cmd += " " + shell_quoted(b);
  for (const auto& [path, value] : s.overrides(run)) {
    cmd += " " + shell_quoted(path + "=" + (path == "experiment/output" ? dir + "/again" : value));
  }
  std::string grld_out;
  ASSERT_EQ(run_command(cmd, &grld_out), 0) << grld_out;
  EXPECT_EQ(returns_of(dir + "/again-0.txt"), returns_of(run.dir + "/out-0.txt"));
  EXPECT_TRUE(contains(read_file(run.dir + "/command.txt"), "-s " + std::to_string(run.seed)));
}

TEST(GrlsLocal, OneCoreTwoCoresAndInProcessGiveTheSameSummary) {
  const std::string a = temp_dir("grls_j1"), b = temp_dir("grls_j2"), c = temp_dir("grls_inproc");
  int rc;
  std::string out = grls("-j 1 --plain -q " + shell_quoted(tiny_sweep(a)), &rc);
  ASSERT_EQ(rc, 0) << out;
  out = grls("-j 2 --plain -q " + shell_quoted(tiny_sweep(b)), &rc);
  ASSERT_EQ(rc, 0) << out;
  out = grls("-j 2 --plain -q --in-process " + shell_quoted(tiny_sweep(c)), &rc);
  ASSERT_EQ(rc, 0) << out;
  const std::string sa = read_file(a + "/results/summary.csv");
  ASSERT_FALSE(sa.empty());
  EXPECT_EQ(sa, read_file(b + "/results/summary.csv"));
  EXPECT_EQ(sa, read_file(c + "/results/summary.csv"));
  EXPECT_EQ(read_file(a + "/results/summary.md"), read_file(b + "/results/summary.md"));
  // The plot: one marker per point, the same whichever executor ran the sweep.
  const std::string svg = read_file(a + "/results/summary.svg");
  size_t markers = 0;
  for (size_t pos = 0; (pos = svg.find("<circle", pos)) != std::string::npos; ++pos) ++markers;
  EXPECT_EQ(markers, 4u) << svg;
  EXPECT_EQ(svg, read_file(c + "/results/summary.svg"));
}

TEST(GrlsLocal, RerunSkipsCompleteRunsAndResumesAfterAKill) {
  const std::string ref = temp_dir("grls_resume_ref"), dir = temp_dir("grls_resume");
  // One run at a time, so that the kill lands in the middle of the sweep.
  int rc;
  // Longer runs (30 test episodes), so that the kill surely lands in the middle of the sweep.
  std::string out = grls("-j 2 --plain -q " + shell_quoted(tiny_sweep(ref, 330)), &rc);
  ASSERT_EQ(rc, 0) << out;

  const std::string file = tiny_sweep(dir, 330);
  const Sweep s = sweep::load(file);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setpgid(0, 0);
    const std::string bin = binary_path("grls");
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    execl(bin.c_str(), bin.c_str(), "-j", "1", "--plain", "-q", file.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  // Kill grls and its grld children (SIGKILL: no chance to clean up) once some runs are done.
  size_t done = 0;
  for (int i = 0; i < 3000 && done < 3; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    done = 0;
    for (const auto& r : s.expanded) done += sweep::state(r) == sweep::RunState::kDone;
  }
  kill(-pid, SIGKILL);
  int status;
  waitpid(pid, &status, 0);
  done = 0;
  std::map<std::string, fs::file_time_type> times;
  for (const auto& r : s.expanded) {
    if (sweep::state(r) == sweep::RunState::kDone) {
      ++done;
      times[r.id] = fs::last_write_time(r.dir + "/result.yaml");
    }
  }
  ASSERT_GE(done, 3u);
  ASSERT_LT(done, s.expanded.size()) << "the sweep ended before the kill";

  out = grls("-j 2 --plain -q " + shell_quoted(file), &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_TRUE(contains(out, std::to_string(s.expanded.size() - done) + " to do")) << out;
  for (const auto& [id, t] : times) {
    EXPECT_EQ(fs::last_write_time(s.find_run(id)->dir + "/result.yaml"), t) << id << " was rerun";
  }
  EXPECT_EQ(read_file(dir + "/results/summary.csv"), read_file(ref + "/results/summary.csv"));

  // Nothing left: a third run does nothing and writes the same summary.
  out = grls("--plain -q " + shell_quoted(file), &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_TRUE(contains(out, " 0 to do")) << out;
  EXPECT_EQ(read_file(dir + "/results/summary.csv"), read_file(ref + "/results/summary.csv"));
}

TEST(GrlsLocal, AFailedRunIsRecordedAndDoesNotStopTheOthers) {
  const std::string dir = temp_dir("grls_fail");
  const std::string file = write(dir, "f.yaml",
                                 "base: " + source_path("cfg/pendulum/sarsa_tc.yaml") +
                                     "\nset:\n  experiment/trials: 11\n"
                                     "  experiment/agent/policy/projector/memory: 65536\n"
                                     "parameters:\n"
                                     "  experiment/agent/predictor/lambda: [0.5, lots, 0.7]\n"
                                     "runs: 2\nresults: " +
                                     dir + "/results\n");
  int rc;
  const std::string out = grls("-j 2 --plain " + shell_quoted(file), &rc);
  EXPECT_EQ(rc, 3) << out;
  const Sweep s = sweep::load(file);
  for (const auto& r : s.expanded) {
    EXPECT_EQ(sweep::state(r), r.point == 1 ? sweep::RunState::kFailed : sweep::RunState::kDone)
        << r.id;
  }
  const std::string error = read_file(s.expanded[2].dir + "/error.txt");
  EXPECT_TRUE(contains(error, "grld exited with status 1")) << error;
  EXPECT_TRUE(contains(error, "lambda")) << error;
  const std::string md = read_file(dir + "/results/summary.md");
  EXPECT_TRUE(contains(md, "## Failed runs")) << md;
  EXPECT_TRUE(contains(md, s.expanded[3].id + ": grld exited with status 1")) << md;
  EXPECT_TRUE(contains(md, "4 completed, 2 failed, 0 pending")) << md;
  const auto lines = rows(read_file(dir + "/results/summary.csv"));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_TRUE(contains(lines[2], ",lots,2,0,2,,,,,")) << lines[2];
}

// --- other executors -------------------------------------------------------------------------

TEST(GrlsSlurm, DryRunPrintsTheArrayScriptAndSubmitsNothing) {
  const std::string dir = temp_dir("grls_slurm_dry");
  int rc;
  const std::string out =
      grls("--slurm --chunk 3 --dry-run --sbatch=--partition=grls " + shell_quoted(tiny_sweep(dir)),
           &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_TRUE(contains(out, "#SBATCH --array=0-2\n")) << out;  // 8 runs in chunks of 3
  EXPECT_TRUE(contains(out, "--task \"$SLURM_ARRAY_TASK_ID\"")) << out;
  EXPECT_TRUE(contains(out, "sbatch --parsable --partition=grls ")) << out;
  EXPECT_FALSE(fs::exists(dir + "/results")) << "a dry run wrote files";
}

TEST(GrlsSlurm, ASingleNodeClusterGivesTheLocalSummary) {
  const std::string script = source_path("tests/apps/slurm_local.sh");
  const std::string cluster = temp_dir("grls_slurm_cluster");
  std::string conf;
  const int start = run_command(
      "sh " + shell_quoted(script) + " start " + shell_quoted(cluster) + " 2>&1", &conf);
  if (start == 77) GTEST_SKIP() << "Slurm is not installed: " << conf;
  struct Stop {
    std::string cmd;
    ~Stop() {
      std::string ignored;
      run_command(cmd, &ignored);
    }
  } stop{"sh " + shell_quoted(script) + " stop " + shell_quoted(cluster)};
  ASSERT_EQ(start, 0) << conf << read_file(cluster + "/slurmctld.log")
                      << read_file(cluster + "/slurmd.log");
  conf = text::trim(conf);

  const std::string ref = temp_dir("grls_slurm_ref"), dir = temp_dir("grls_slurm");
  int rc;
  std::string out = grls("-j 2 --plain -q " + shell_quoted(tiny_sweep(ref)), &rc);
  ASSERT_EQ(rc, 0) << out;
  out.clear();
  rc = run_command("SLURM_CONF=" + shell_quoted(conf) + " " + binary_path("grls") +
                       " --slurm --chunk 3 --wait --plain -q " + shell_quoted(tiny_sweep(dir)),
                   &out);
  ASSERT_EQ(rc, 0) << out << read_file(cluster + "/slurmctld.log");
  EXPECT_TRUE(contains(out, "as 3 array tasks")) << out;
  EXPECT_EQ(read_file(dir + "/results/summary.csv"), read_file(ref + "/results/summary.csv"));
  EXPECT_EQ(read_file(dir + "/results/summary.md"), read_file(ref + "/results/summary.md"));
  const Sweep s = sweep::load(dir + "/tiny.yaml");
  EXPECT_TRUE(contains(read_file(s.expanded[0].dir + "/result.yaml"), "executor: slurm"));
}

TEST(GrlsMpi, OpenMpiRanksGiveTheLocalSummary) {
  std::string help;
  run_command(binary_path("grls") + " --help", &help);
  std::string which;
  if (run_command("command -v mpirun", &which) != 0) GTEST_SKIP() << "mpirun not found";
  const std::string ref = temp_dir("grls_mpi_ref"), dir = temp_dir("grls_mpi");
  int rc;
  std::string out = grls("-j 2 --plain -q " + shell_quoted(tiny_sweep(ref)), &rc);
  ASSERT_EQ(rc, 0) << out;
  out.clear();
  rc = run_command(without_leak_check() + "mpirun --oversubscribe --allow-run-as-root -np 3 " +
                       binary_path("grls") + " --mpi --plain -q " + shell_quoted(tiny_sweep(dir)),
                   &out);
  if (contains(out, "built without MPI")) GTEST_SKIP() << out;
  ASSERT_EQ(rc, 0) << out;
  EXPECT_TRUE(contains(out, "on 3 MPI ranks")) << out;
  EXPECT_EQ(read_file(dir + "/results/summary.csv"), read_file(ref + "/results/summary.csv"));
  EXPECT_EQ(read_file(dir + "/results/summary.md"), read_file(ref + "/results/summary.md"));
}

}  // namespace
}  // namespace grl::testing
