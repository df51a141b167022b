// The bad-input catalogue: one test per failure class, each running the real grld. Every failure
// must end with exactly one error line on stderr that names the file and the object path, a
// non-zero exit status, and no partial output file (no "*.part", no temporary save file).
//
// Classes covered elsewhere (not repeated here):
//   unknown type, unknown key, wrong kind, out-of-range value, output directory that is a file
//     - Grld.ConfigurationErrorsAreOneReadableLineAndExitCodeOne (tests/apps/grld_test.cpp)
//   missing configuration file - Grld.MissingFileSuggestsASimilarOne
//   save file from another configuration - Grld.SavedPolicyIsLoadedByLoadFileAndRefusedByAnother...
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "support/test_util.h"

namespace grl::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

const std::string& reference() {
  static const std::string path = source_path("cfg/pendulum/sarsa_tc.yaml");
  return path;
}

// Runs grld in `dir` with -q (so that only errors are printed) and the given quoted arguments.
int grld_in(const std::string& dir, const std::string& args, std::string* output,
            const std::string& prefix = "") {
  return run_command(
      "cd " + shell_quoted(dir) + " && " + prefix + binary_path("grld") + " -q " + args, output);
}

// Files in `dir` (recursively) that are left-overs of an unfinished write.
std::vector<std::string> partial_files(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (contains(name, ".part") || contains(name, ".tmp.")) out.push_back(e.path().string());
  }
  return out;
}

// The contract: status, one "grld: error:" line containing every part, and no partial files.
void expect_failure(int status, const std::string& output, const std::string& dir,
                    std::initializer_list<std::string> parts, int expected_status = -1) {
  EXPECT_NE(status, 0) << output;
  if (expected_status >= 0) {
    EXPECT_EQ(status, expected_status) << output;
  }
  const std::vector<std::string> lines = lines_of(output);
  ASSERT_EQ(lines.size(), 1u) << output;
  EXPECT_EQ(lines[0].rfind("grld: error: ", 0), 0u) << output;
  for (const std::string& part : parts) {
    EXPECT_TRUE(contains(lines[0], part)) << "'" << part << "' missing in: " << output;
  }
  EXPECT_EQ(partial_files(dir), std::vector<std::string>()) << "partial files left behind";
}

std::string write(const std::string& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

TEST(BadInput, MalformedYamlNamesFileLineAndColumn) {
  const std::string dir = temp_dir("bad_yaml");
  const std::string file =
      write(dir + "/broken.yaml", "experiment:\n  type: experiment/online_learning\n  runs: [1, 2\n");
  std::string out;
  expect_failure(grld_in(dir, shell_quoted(file), &out), out, dir, {file + ":"}, 1);
  // Tabs are not YAML indentation.
  const std::string tabs = write(dir + "/tabs.yaml", "experiment:\n\ttype: experiment/online_learning\n");
  expect_failure(grld_in(dir, shell_quoted(tabs), &out), out, dir, {tabs + ":2:"}, 1);
}

TEST(BadInput, NotANumberIsOutOfEveryRange) {
  const std::string dir = temp_dir("bad_nan_param");
  std::string out;
  expect_failure(
      grld_in(dir, shell_quoted(reference()) + " experiment/agent/predictor/alpha=.nan", &out), out,
      dir, {"command line", "experiment/agent/predictor/alpha: ", "found '.nan'"}, 1);
  expect_failure(
      grld_in(dir, shell_quoted(reference()) + " experiment/environment/model/control_step=.nan",
              &out),
      out, dir, {"experiment/environment/model/control_step: "}, 1);
}

TEST(BadInput, MissingLoadFileNamesTheFileAndTheObject) {
  const std::string dir = temp_dir("bad_load_missing");
  std::string out;
  expect_failure(grld_in(dir,
                         shell_quoted(reference()) + " experiment/trials=1 experiment/load_file=" +
                             shell_quoted(dir + "/nothing-run$run") +
                             " experiment/output=" + shell_quoted(dir + "/out"),
                         &out),
                 out, dir,
                 {"experiment/agent/policy/representation: ",
                  dir + "/nothing-run0-_experiment_agent_policy_representation.dat"});
  EXPECT_FALSE(fs::exists(dir + "/out-0.txt"));
}

TEST(BadInput, UnwritableOutputDirectory) {
  const std::string dir = temp_dir("bad_output_dir");
  std::string out;
  // Nobody, not even root, can create a directory in /proc.
  expect_failure(grld_in(dir,
                         shell_quoted(reference()) +
                             " experiment/trials=1 experiment/output=/proc/grl-test/out",
                         &out),
                 out, dir, {"/proc/grl-test"});
  // A directory that exists but refuses new files.
  expect_failure(
      grld_in(dir, shell_quoted(reference()) + " experiment/trials=1 experiment/output=/proc/out",
              &out),
      out, dir, {"/proc/out"});
}

TEST(BadInput, DiskFullLeavesNoPartialFile) {
  // A file size limit makes writes fail as on a full disk (EFBIG instead of ENOSPC; SIGXFSZ is
  // ignored so that the write returns the error). One block: the configuration written at the
  // start fails; four blocks: the configuration fits, the episode log fails after some lines.
  for (const auto& [blocks, failing] : {std::pair<int, std::string>{1, "/out.yaml"},
                                        std::pair<int, std::string>{4, "/out-0.txt"}}) {
    const std::string dir = temp_dir("bad_disk_full_" + std::to_string(blocks));
    std::string out;
    const int status =
        grld_in(dir,
                shell_quoted(reference()) +
                    " experiment/trials=200 experiment/test_interval=0 experiment/output=" +
                    shell_quoted(dir + "/out"),
                &out, "trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; ");
    expect_failure(status, out, dir, {reference() + ": ", dir + failing});
    EXPECT_FALSE(fs::exists(dir + "/out-0.txt")) << "an incomplete output file was left";
  }
}

TEST(BadInput, DivergingLearnedValueIsReportedWithThePath) {
  const std::string dir = temp_dir("bad_learned_nan");
  std::string out;
  // Initial values at the ends of the double range: the first TD error overflows to infinity.
  const int status =
      grld_in(dir,
              shell_quoted(reference()) +
                  " experiment/trials=5 experiment/agent/policy/representation/init_min=[-1e308]"
                  " experiment/agent/policy/representation/init_max=[1e308] experiment/output=" +
                  shell_quoted(dir + "/out"),
              &out);
  expect_failure(status, out, dir,
                 {reference() + ": ", "experiment/agent/policy/representation: ", "finite"});
  EXPECT_FALSE(fs::exists(dir + "/out-0.txt")) << "an incomplete output file was left";
}

TEST(BadInput, EnvironmentReturningNaNIsReportedWithThePathAndStep) {
  const std::string dir = temp_dir("bad_env_nan");
  // A start velocity at the end of the double range: the first reward is -inf + inf = NaN.
  const std::string file = write(dir + "/nan_env.yaml", R"(experiment:
  type: experiment/online_learning
  trials: 3
  output: out
  environment:
    type: environment/modeled
    model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
    task: {type: task/pendulum/regulator, start: [0, 1e308], stddev: [0, 0]}
  agent:
    type: agent/fixed
    policy: {type: mapping/policy/random}
)");
  std::string out;
  expect_failure(grld_in(dir, shell_quoted(file), &out), out, dir,
                 {file + ": ", "experiment/environment: ", "reward is not finite at step 1"});
  EXPECT_FALSE(fs::exists(dir + "/out-0.txt")) << "an incomplete output file was left";
}

TEST(BadInput, TruncatedSaveFileIsRefused) {
  const std::string dir = temp_dir("bad_truncated_save");
  std::string out;
  ASSERT_EQ(grld_in(dir,
                    shell_quoted(reference()) +
                        " experiment/trials=2 experiment/save_every=run experiment/output=" +
                        shell_quoted(dir + "/learned"),
                    &out),
            0)
      << out;
  const std::string saved = dir + "/learned-run0-_experiment_agent_policy_representation.dat";
  ASSERT_TRUE(fs::exists(saved));
  fs::resize_file(saved, fs::file_size(saved) / 2);
  expect_failure(grld_in(dir,
                         shell_quoted(reference()) + " experiment/trials=1 experiment/load_file=" +
                             shell_quoted(dir + "/learned-run$run") +
                             " experiment/output=" + shell_quoted(dir + "/loaded"),
                         &out),
                 out, dir, {"experiment/agent/policy/representation: ", saved, "truncated"});
  EXPECT_FALSE(fs::exists(dir + "/loaded-0.txt"));
  // An empty file and a file of another kind are refused the same way.
  fs::resize_file(saved, 0);
  expect_failure(grld_in(dir,
                         shell_quoted(reference()) + " experiment/trials=1 experiment/load_file=" +
                             shell_quoted(dir + "/learned-run$run"),
                         &out),
                 out, dir, {"experiment/agent/policy/representation: ", saved});
  write(saved, "trial,reward\n1,2\n");
  expect_failure(grld_in(dir,
                         shell_quoted(reference()) + " experiment/trials=1 experiment/load_file=" +
                             shell_quoted(dir + "/learned-run$run"),
                         &out),
                 out, dir, {"experiment/agent/policy/representation: ", saved});
}

}  // namespace
}  // namespace grl::testing
