#include "run.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

#include "grl/core/errors.h"
#include "grl/core/io.h"
#include "grl/core/log.h"
#include "grl/core/stop.h"
#include "grl/core/text.h"
#include "grl/core/tree.h"
#include "grl/experiments/experiment.h"

extern char** environ;

namespace grl::sweep {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_interrupted{false};
std::mutex g_children_mutex;
std::set<pid_t> g_children;

void on_signal(int) {
  g_interrupted = true;
  grl::request_stop();
}

std::string full(double x) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                        "0123456789_-+=./:,@%") == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string tail(const std::string& file, size_t lines) {
  std::ifstream in(file);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) {
    if (!text::trim(line).empty()) all.push_back(line);
  }
  const size_t from = all.size() > lines ? all.size() - lines : 0;
  std::string out;
  for (size_t i = from; i < all.size(); ++i) out += all[i] + "\n";
  return out;
}

void write_result(const Sweep& sweep, const Run& run, const RunOptions& options, double seconds) {
  const Metrics m = metrics_of_curve(read_returns(run.dir), sweep.fraction);
  std::ostringstream os;
  os << "id: " << run.id << "\npoint: " << sweep.points[run.point].id
     << "\nreplicate: " << run.replicate << "\nseed: " << run.seed << "\nepisodes: " << m.episodes
     << "\nfinal: " << full(m.final) << "\nauc: " << full(m.auc) << "\nseconds: " << full(seconds)
     << "\nexecutor: " << options.executor << "\n";
  write_file_atomically(run.dir + "/result.yaml", os.str());
}

void write_error(const Run& run, const std::string& message) {
  write_file_atomically(run.dir + "/error.txt", message.back() == '\n' ? message : message + "\n");
}

// Runs grld as a child; returns "" on success, else the error.
std::string run_child(const Sweep& sweep, const Run& run, const RunOptions& options,
                      const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string out = run.dir + "/stdout.txt", err = run.dir + "/stderr.txt";
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  int rc;
  {
    // Spawning under the lock means an interruption either sees this child or happens before it
    // starts (and then the check below stops it).
    std::lock_guard<std::mutex> lock(g_children_mutex);
    if (g_interrupted) {
      posix_spawn_file_actions_destroy(&actions);
      return "interrupted";
    }
    rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    if (rc == 0) g_children.insert(pid);
  }
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return "cannot start " + args[0] + ": " + std::strerror(rc);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  {
    std::lock_guard<std::mutex> lock(g_children_mutex);
    g_children.erase(pid);
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  std::string why = WIFEXITED(status)
                        ? "grld exited with status " + std::to_string(WEXITSTATUS(status))
                        : "grld was killed by signal " + std::to_string(WTERMSIG(status));
  // First line: the reason with grld's own last word (usually its "grld: error: ..." line).
  const std::string last = tail(err, 1);
  if (!last.empty()) why += ": " + text::trim(last);
  return why + "\n" + tail(err, 20);
}

std::string run_in_process(const Sweep& sweep, const Run& run) {
  try {
    ConfigTree::Options o;
    o.seed = run.seed;
    o.seed_given = true;
    ConfigTree tree(o);
    for (const auto& b : sweep.base) tree.load_file(b);
    for (const auto& [path, value] : sweep.overrides(run)) tree.override_value(path, value);
    tree.instantiate();
    auto* experiment = tree.get<Experiment>("experiment");
    if (experiment == nullptr) {
      throw ConfigError("'experiment' must be an object whose type starts with 'experiment/'",
                        "experiment");
    }
    experiment->run();
  } catch (const std::exception& e) {
    return std::string("error: ") + e.what();
  }
  return "";
}

}  // namespace

void install_signal_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupted() { return g_interrupted; }

void interrupt() {
  g_interrupted = true;
  grl::request_stop();
  std::lock_guard<std::mutex> lock(g_children_mutex);
  for (pid_t pid : g_children) kill(pid, SIGTERM);
}

RunState state(const Run& run) {
  std::error_code ec;
  if (fs::exists(run.dir + "/result.yaml", ec)) return RunState::kDone;
  if (fs::exists(run.dir + "/error.txt", ec)) return RunState::kFailed;
  return RunState::kPending;
}

Metrics metrics_of_curve(const std::vector<double>& returns, double fraction) {
  Metrics m;
  m.episodes = returns.size();
  if (returns.empty()) return m;
  const size_t n = returns.size();
  const size_t last = std::clamp<size_t>(
      static_cast<size_t>(std::ceil(fraction * static_cast<double>(n) - 1e-9)), 1, n);
  double sum = 0, tail_sum = 0;
  for (size_t i = 0; i < n; ++i) {
    sum += returns[i];
    if (i >= n - last) tail_sum += returns[i];
  }
  m.auc = sum / static_cast<double>(n);
  m.final = tail_sum / static_cast<double>(last);
  return m;
}

std::vector<double> read_returns(const std::string& dir) {
  // Output files out-<r>.txt in the order of r; their curves are joined (a base experiment with
  // several runs of its own contributes all of them).
  std::vector<std::pair<long, std::string>> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!text::starts_with(name, "out-") || !text::ends_with(name, ".txt")) continue;
    const std::string mid = name.substr(4, name.size() - 8);
    if (mid.empty() || mid.find_first_not_of("0123456789") != std::string::npos) continue;
    files.emplace_back(std::stol(mid), e.path().string());
  }
  std::sort(files.begin(), files.end());
  std::vector<double> returns;
  for (const auto& [r, file] : files) {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream cols(line);
      std::string trial, steps, ret;
      double d;
      if (!(cols >> trial >> steps >> ret) || !text::parse_double(ret, &d)) {
        throw Error("unexpected line in " + file + ": '" + line + "'");
      }
      returns.push_back(d);
    }
  }
  if (returns.empty()) {
    throw Error("the experiment wrote no episodes to " + dir +
                "/out-*.txt (is the sweep's 'output' the experiment's output parameter?)");
  }
  return returns;
}

bool execute(const Sweep& sweep, const Run& run, const RunOptions& options) {
  std::error_code ec;
  fs::create_directories(run.dir, ec);
  if (ec) {
    log::error("grls", "cannot create " + run.dir + ": " + ec.message());
    return false;
  }
  // Leftovers of an earlier, interrupted or failed attempt.
  for (const auto& e : fs::directory_iterator(run.dir, ec)) fs::remove_all(e.path(), ec);

  std::vector<std::string> args = {options.grld, "-q", "--plain", "-s", std::to_string(run.seed)};
  for (const auto& b : sweep.base) args.push_back(b);
  for (const auto& [path, value] : sweep.overrides(run)) args.push_back(path + "=" + value);
  std::string command;
  for (const auto& a : args) {
    if (!command.empty()) command += ' ';
    command += shell_quote(a);
  }
  write_file_atomically(run.dir + "/command.txt", command + "\n");

  const auto start = std::chrono::steady_clock::now();
  const std::string error =
      options.in_process ? run_in_process(sweep, run) : run_child(sweep, run, options, args);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (interrupted()) return false;  // neither complete nor failed: a rerun repeats it
  try {
    if (!error.empty()) {
      write_error(run, error);
      return false;
    }
    write_result(sweep, run, options, seconds);
    return true;
  } catch (const std::exception& e) {
    try {
      write_error(run, e.what());
    } catch (const std::exception&) {
    }
    return false;
  }
}

std::vector<const Run*> pending(const Sweep& sweep) {
  std::vector<const Run*> out;
  for (const Run& r : sweep.expanded) {
    if (state(r) != RunState::kDone) out.push_back(&r);
  }
  return out;
}

}  // namespace grl::sweep
