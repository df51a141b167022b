#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "executors.h"
#include "grl/core/errors.h"
#include "grl/core/io.h"
#include "grl/core/text.h"

namespace grl::sweep {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string duration(double s) {
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", t / 3600, (t / 60) % 60);
  } else if (t >= 60) {
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", t / 60, t % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%lds", t);
  }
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

}  // namespace

struct ProgressBar::State {
  size_t total = 0;
  std::atomic<size_t> done{0}, failed{0};
  bool draw = false, drawn = false;
  Clock::time_point start = Clock::now();
};

ProgressBar::ProgressBar(size_t total, bool draw) : state_(std::make_shared<State>()) {
  state_->total = total;
  state_->draw = draw;
}

void ProgressBar::finished(bool ok) {
  ++state_->done;
  if (!ok) ++state_->failed;
}

void ProgressBar::draw() {
  if (!state_->draw) return;
  const size_t done = state_->done, failed = state_->failed, total = state_->total;
  const double elapsed = std::chrono::duration<double>(Clock::now() - state_->start).count();
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::ostringstream os;
  os << "\r\033[K[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done
     << '/' << total << " runs";
  if (failed) os << " | " << failed << " failed";
  if (done > 0 && elapsed > 0) {
    os << " | " << grl::text::format_fixed(static_cast<double>(done) / elapsed * 60, 1)
       << " runs/min | ETA "
       << duration(elapsed / static_cast<double>(done) * static_cast<double>(total - done));
  }
  os << " | " << duration(elapsed);
  std::cerr << os.str() << std::flush;
  state_->drawn = true;
}

void ProgressBar::close(const std::string& what) {
  if (state_->drawn) std::cerr << "\r\033[K";
  const double elapsed = std::chrono::duration<double>(Clock::now() - state_->start).count();
  std::cerr << "grls: " << state_->done << " of " << state_->total << " runs " << what;
  if (state_->failed) std::cerr << " (" << state_->failed << " failed)";
  std::cerr << " in " << grl::text::format_fixed(elapsed, 2) << " s" << std::endl;
}

size_t run_local(const Sweep& sweep, const std::vector<const Run*>& todo, const RunOptions& options,
                 int jobs, bool bar) {
  ProgressBar progress(todo.size(), bar);
  std::atomic<size_t> next{0}, failed{0};
  std::atomic<int> running{0};
  const int n =
      static_cast<int>(std::min<size_t>(static_cast<size_t>(std::max(1, jobs)), todo.size()));
  std::vector<std::thread> workers;
  running = n;
  for (int w = 0; w < n; ++w) {
    workers.emplace_back([&] {
      for (size_t i; !interrupted() && (i = next++) < todo.size();) {
        const bool ok = execute(sweep, *todo[i], options);
        if (interrupted()) break;
        if (!ok) ++failed;
        progress.finished(ok);
      }
      --running;
    });
  }
  bool stopping = false;
  while (running > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (interrupted() && !stopping) {
      stopping = true;
      interrupt();  // stop the running children; their runs stay incomplete
    }
    progress.draw();
  }
  for (auto& t : workers) t.join();
  progress.close(interrupted() ? "done before the interruption" : "done");
  return failed;
}

std::string slurm_script(const Sweep& sweep, const SlurmOptions& options,
                         const std::string& task_file, size_t tasks, const std::string& log_dir) {
  std::ostringstream os;
  os << "#!/bin/sh\n"
     << "# Sweep " << sweep.name << ": " << tasks << " array tasks, " << options.chunk
     << " run(s) each, from " << sweep.file << "\n"
     << "#SBATCH --job-name=grls-" << sweep.name << "\n"
     << "#SBATCH --array=0-" << (tasks - 1) << "\n"
     << "#SBATCH --ntasks=1\n"
     << "#SBATCH --cpus-per-task=1\n"
     << "#SBATCH --output=" << log_dir << "/task-%a.log\n"
     << "exec " << shell_quote(options.grls);
  for (const auto& f : options.forward) os << ' ' << shell_quote(f);
  os << " --plain --task-file " << shell_quote(task_file) << " --task \"$SLURM_ARRAY_TASK_ID\" "
     << shell_quote(sweep.file) << "\n";
  return os.str();
}

int run_slurm(const Sweep& sweep, const std::vector<const Run*>& todo,
              const SlurmOptions& options) {
  if (todo.empty()) {
    std::cerr << "grls: every run is complete; nothing to submit" << std::endl;
    return 0;
  }
  const size_t chunk = std::max<size_t>(1, options.chunk);
  const size_t tasks = (todo.size() + chunk - 1) / chunk;
  std::ostringstream list;
  for (size_t t = 0; t < tasks; ++t) {
    for (size_t i = t * chunk; i < std::min(todo.size(), (t + 1) * chunk); ++i) {
      list << (i > t * chunk ? " " : "") << todo[i]->id;
    }
    list << '\n';
  }
  // A new directory per submission, so a resubmission never rewrites a running job's task list.
  const auto stamp = std::chrono::duration_cast<std::chrono::milliseconds>(
                         std::chrono::system_clock::now().time_since_epoch())
                         .count();
  const std::string dir = sweep.results + "/slurm/" + std::to_string(stamp);
  const std::string task_file = dir + "/tasks.txt", script_file = dir + "/array.sh";
  const std::string script = slurm_script(sweep, options, task_file, tasks, dir);
  std::string command = "sbatch --parsable";
  if (options.wait) command += " --wait";
  for (const auto& a : options.sbatch) {
    command += ' ';
    command += shell_quote(a);
  }
  command += ' ';
  command += shell_quote(script_file);
  if (options.dry_run) {
    std::cout << "# " << script_file << "\n"
              << script << "\n# " << task_file << " (" << tasks << " lines; the first ones)\n";
    std::istringstream in(list.str());
    std::string line;
    for (int i = 0; i < 5 && std::getline(in, line); ++i) std::cout << line << '\n';
    std::cout << "\n# submit with\n" << command << std::endl;
    return 0;
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create " + dir + ": " + ec.message());
  write_file_atomically(task_file, list.str());
  write_file_atomically(script_file, script);
  std::cerr << "grls: submitting " << todo.size() << " runs as " << tasks
            << " array tasks: " << command << std::endl;
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

size_t run_task(const Sweep& sweep, const std::string& task_file, size_t task,
                const RunOptions& options) {
  std::ifstream in(task_file);
  if (!in) throw Error("cannot read the task list " + task_file);
  std::string line;
  for (size_t i = 0; i <= task; ++i) {
    if (!std::getline(in, line)) {
      throw Error("the task list " + task_file + " has no task " + std::to_string(task));
    }
  }
  size_t failed = 0;
  std::istringstream ids(line);
  for (std::string id; ids >> id && !interrupted();) {
    const Run* run = sweep.find_run(id);
    if (run == nullptr) {
      throw Error("run " + id + " of " + task_file + " is not part of the sweep " + sweep.file +
                  " (was the sweep file changed after submitting?)");
    }
    if (state(*run) == RunState::kDone) continue;
    if (!execute(sweep, *run, options) && !interrupted()) ++failed;
  }
  return failed;
}

}  // namespace grl::sweep
