// Interruption of grld run as a child process: SIGTERM stops it cleanly like SIGINT (complete
// output files, finished lines only, no ".part"; SIGINT itself is Grld.InterruptLeaves... in
// grld_test.cpp), and a run killed with SIGKILL can be resumed from its last save: the saved
// policy is complete and, loaded into a new run, repeats the test episode it was saved after.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <vector>

#include "support/test_util.h"

namespace grl::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> rows_of(const std::string& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_file(file));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream cols(line);
    std::vector<std::string> c;
    for (std::string s; cols >> s;) c.push_back(s);
    rows.push_back(c);
  }
  return rows;
}

const std::string& reference() {
  static const std::string path = shell_quoted(source_path("cfg/pendulum/sarsa_tc.yaml"));
  return path;
}

// Starts grld in `dir` with `args` in the background, waits until `file` has at least `lines`
// lines, sends `signal`, waits for the exit (at most 10 s, then SIGKILL) and returns the output
// of the script, which ends with "status=<exit status>".
std::string run_and_signal(const std::string& dir, const std::string& args,
                           const std::string& file, int lines, const std::string& signal) {
  const std::string script =
      "cd " + shell_quoted(dir) + " && " + binary_path("grld") + " " + args +
      " > log 2>&1 & pid=$!; i=0; "
      "while [ $i -lt 1200 ] && ! { [ -f " +
      shell_quoted(file) + " ] && [ $(wc -l < " + shell_quoted(file) + ") -ge " +
      std::to_string(lines) +
      " ]; }; do sleep 0.05; i=$((i+1)); done; "
      "kill -" +
      signal +
      " $pid; j=0; while kill -0 $pid 2>/dev/null && [ $j -lt 200 ]; do "
      "sleep 0.05; j=$((j+1)); done; kill -KILL $pid 2>/dev/null; wait $pid; echo status=$?";
  std::string out;
  run_command(script, &out);
  return out;
}

TEST(Interrupt, SigtermLeavesCompleteFilesAndExitCode130) {
  const std::string dir = temp_dir("interrupt_term");
  const std::string part = dir + "/out-0.txt.part";
  const std::string out = run_and_signal(
      dir,
      reference() + " experiment/trials=0 experiment/test_interval=1 experiment/output=out", part,
      4, "TERM");
  const std::string log = read_file(dir + "/log");
  EXPECT_TRUE(contains(out, "status=130")) << out << log;
  EXPECT_TRUE(contains(log, "interrupted")) << log;
  EXPECT_FALSE(fs::exists(part)) << "the partial file was left behind";
  const std::string text = read_file(dir + "/out-0.txt");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the last line is cut";
  const auto rows = rows_of(dir + "/out-0.txt");
  ASSERT_GE(rows.size(), 3u);
  for (size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size()) << "a line is incomplete";
    EXPECT_EQ(rows[i][0], std::to_string(i + 1)) << "trial numbers are consecutive";
  }
  // The configuration written at the start is complete too.
  EXPECT_TRUE(contains(read_file(dir + "/out.yaml"), "experiment:"));
}

TEST(Interrupt, KilledRunResumesFromItsLastSave) {
  const std::string dir = temp_dir("interrupt_resume");
  const std::string part = dir + "/out-0.txt.part";
  // Saves the policy after every test episode (every second episode); killed without warning.
  const std::string out = run_and_signal(
      dir,
      "-s 4 " + reference() +
          " experiment/trials=0 experiment/test_interval=1 experiment/save_every=test"
          " experiment/output=out",
      part, 6, "KILL");
  EXPECT_TRUE(contains(out, "status=137")) << out << read_file(dir + "/log");
  // The finished lines of the killed run (the partial file stays after SIGKILL; it only ever
  // holds whole lines up to the last finished episode, plus at most one line being written).
  const auto rows = rows_of(part);
  ASSERT_GE(rows.size(), 5u);
  // The last save: the highest trial index with a save file (saves are renamed into place when
  // complete, so a kill during a save leaves only a temporary file, never a short save file).
  int64_t last = -1;
  const std::regex saved("out-run0-trial([0-9]+)-_experiment_agent_policy_representation\\.dat");
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    std::smatch m;
    if (std::regex_match(name, m, saved)) last = std::max<int64_t>(last, std::stoll(m[1]));
  }
  ASSERT_GE(last, 1) << "no save file";
  // Episode index tt = 2k+1 is the k-th test (trial number k+1 in the output).
  ASSERT_EQ(last % 2, 1);
  const size_t reported = static_cast<size_t>(last / 2);
  ASSERT_LT(reported, rows.size());
  // Resume: a new process loads the last save and tests it at once (another seed: the greedy
  // test does not depend on it); it repeats the test episode the save was made after.
  std::string log;
  ASSERT_EQ(run_command(
                "cd " + shell_quoted(dir) + " && " + binary_path("grld") + " -q -s 9 " +
                    reference() + " experiment/trials=1 experiment/test_interval=0 " +
                    shell_quoted("experiment/load_file=out-run$run-trial" + std::to_string(last)) +
                    " experiment/output=resumed",
                &log),
            0)
      << log;
  const auto resumed = rows_of(dir + "/resumed-0.txt");
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(resumed[0][2], rows[reported][2]) << "the resumed policy is not the saved one";
  // And learning continues from it: a longer resumed run writes complete lines.
  ASSERT_EQ(run_command(
                "cd " + shell_quoted(dir) + " && " + binary_path("grld") + " -q -s 4 " +
                    reference() + " experiment/trials=6 experiment/test_interval=1 " +
                    shell_quoted("experiment/load_file=out-run$run-trial" + std::to_string(last)) +
                    " experiment/output=continued",
                &log),
            0)
      << log;
  EXPECT_EQ(rows_of(dir + "/continued-0.txt").size(), 3u);
}

}  // namespace
}  // namespace grl::testing
