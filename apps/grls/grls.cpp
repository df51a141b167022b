// grls: parameter studies. Expands a sweep file into runs of grld (or of the library, in
// process) and executes them with local processes, as a Slurm job array, or on MPI ranks; then
// writes a summary of every point. See docs/sweeps.md.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "executors.h"
#include "grl/core/errors.h"
#include "grl/core/io.h"
#include "grl/core/log.h"
#include "run.h"
#include "summary.h"
#include "sweep.h"

namespace {

namespace fs = std::filesystem;
using namespace grl::sweep;

std::string self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

void write_manifest(const Sweep& sweep) {
  std::ostringstream os;
  os << "run,point,replicate,seed";
  for (const auto& p : sweep.parameters) os << ',' << p.path;
  os << '\n';
  for (const Run& r : sweep.expanded) {
    os << r.id << ',' << sweep.points[r.point].id << ',' << r.replicate << ',' << r.seed;
    for (const auto& [path, value] : sweep.points[r.point].overrides) {
      os << ',' << (value.find(',') == std::string::npos ? value : "\"" + value + "\"");
    }
    os << '\n';
  }
  std::error_code ec;
  fs::create_directories(sweep.results, ec);
  if (ec)
    throw grl::Error("cannot create the results directory " + sweep.results + ": " + ec.message());
  grl::write_file_atomically(sweep.results + "/runs.csv", os.str());
}

int finish(const Sweep& sweep, bool quiet) {
  const Summary summary = summarize(sweep);
  write_summary(sweep, summary);
  if (!quiet) std::cout << to_markdown(sweep, summary);
  std::cerr << "grls: summary in " << sweep.results << "/summary.{csv,md,svg}" << std::endl;
  if (summary.failed > 0) return 3;
  return summary.pending > 0 ? 4 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "grls: run a parameter study. Expands a sweep file (base configuration, parameters to vary, "
      "runs per point, results directory) into runs with stable ids and seeds, executes the ones "
      "not yet complete, and writes summary.csv, summary.md and summary.svg to the results directory."};
  std::string file, results, grld, task_file;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int64_t task = -1;
  size_t chunk = 1;
  bool list = false, dry_run = false, summary_only = false, in_process = false, plain = false,
       quiet = false, slurm = false, wait = false, mpi = false;
  std::vector<std::string> sbatch;
  app.add_option("sweep", file, "The sweep file (YAML)")->required();
  app.add_option("-j,--jobs", jobs, "Local runs at a time (default: all cores)")
      ->check(CLI::PositiveNumber);
  app.add_option("-o,--results", results, "Results directory (default: the sweep file's)");
  app.add_option("--grld", grld, "The grld executable (default: the one next to grls)");
  app.add_flag("--in-process", in_process, "Run experiments in the grls process, not as grld");
  app.add_flag("--list", list, "Print every run (id, seed, state, overrides) and exit");
  app.add_flag("--dry-run", dry_run,
               "Print what would run (grld commands, or the Slurm batch script) and exit");
  app.add_flag("--summary", summary_only, "Only (re)write the summary of the results so far");
  app.add_flag("--slurm", slurm, "Submit the runs not yet complete as a Slurm job array");
  app.add_option("--chunk", chunk, "Slurm: runs per array task")->check(CLI::PositiveNumber);
  app.add_option("--sbatch", sbatch, "Slurm: extra sbatch argument (repeatable)")
      ->allow_extra_args(false);
  app.add_flag("--wait", wait, "Slurm: wait for the job array to end, then summarize");
  app.add_flag("--mpi", mpi, "Run on MPI ranks (start with mpirun -np N grls --mpi ...)");
  app.add_option("--task-file", task_file, "Slurm array task: the task list")->group("");
  app.add_option("--task", task, "Slurm array task: the task index")->group("");
  app.add_flag("--plain", plain, "No progress bar");
  app.add_flag("-q,--quiet", quiet, "Do not print the summary table");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  grl::log::set_level(grl::log::kWarning);

  try {
    const Sweep sweep = load(file, results);
    RunOptions options;
    options.grld = grld.empty() ? self_dir() + "/grld" : fs::absolute(grld).string();
    options.in_process = in_process;
    if (!in_process && access(options.grld.c_str(), X_OK) != 0) {
      throw grl::Error("cannot execute grld at " + options.grld + " (give it with --grld)");
    }
    if (list) {
      for (const Run& r : sweep.expanded) {
        const RunState s = state(r);
        std::cout << r.id << "  seed " << r.seed << "  "
                  << (s == RunState::kDone     ? "done   "
                      : s == RunState::kFailed ? "failed "
                                               : "pending")
                  << " ";
        for (const auto& [path, value] : sweep.points[r.point].overrides) {
          std::cout << ' ' << path << '=' << value;
        }
        std::cout << '\n';
      }
      return 0;
    }
    if (summary_only) return finish(sweep, quiet);

    const bool bar = !plain && isatty(STDERR_FILENO);
    install_signal_handlers();
    if (task >= 0 || !task_file.empty()) {
      if (task < 0 || task_file.empty()) throw grl::Error("--task and --task-file go together");
      options.executor = "slurm";
      const size_t failed = run_task(sweep, task_file, static_cast<size_t>(task), options);
      if (interrupted()) return 130;
      return failed ? 3 : 0;
    }
    if (mpi) {
      if (!mpi_available()) throw grl::Error("grls was built without MPI (install libopenmpi-dev)");
      return run_mpi(sweep, options, bar, &argc, &argv);
    }

    const std::vector<const Run*> todo = pending(sweep);
    if (dry_run && !slurm) {
      std::cout << "# " << sweep.expanded.size() << " runs in " << sweep.points.size()
                << " points, " << todo.size() << " not complete:\n";
      for (const Run* r : todo) {
        std::cout << options.grld << " -q --plain -s " << r->seed;
        for (const auto& b : sweep.base) std::cout << ' ' << b;
        for (const auto& [path, value] : sweep.overrides(*r))
          std::cout << " '" << path << '=' << value << "'";
        std::cout << '\n';
      }
      return 0;
    }
    if (!dry_run) write_manifest(sweep);
    if (slurm) {
      SlurmOptions so;
      so.chunk = chunk;
      so.dry_run = dry_run;
      so.wait = wait;
      so.sbatch = sbatch;
      so.grls = self_dir() + "/grls";
      so.forward = {"-o", sweep.results};
      if (!grld.empty()) so.forward.insert(so.forward.end(), {"--grld", options.grld});
      if (in_process) so.forward.push_back("--in-process");
      const int rc = run_slurm(sweep, todo, so);
      if (dry_run) return 0;
      if (!wait) {
        if (rc == 0)
          std::cerr << "grls: submitted; when the job ends, run: grls --summary " << file
                    << std::endl;
        return rc;
      }
      if (rc != 0) std::cerr << "grls: sbatch --wait exited with status " << rc << std::endl;
      return finish(sweep, quiet);
    }
    std::cerr << "grls: " << sweep.expanded.size() << " runs in " << sweep.points.size()
              << " points, " << todo.size() << " to do, "
              << std::min<size_t>(jobs, std::max<size_t>(1, todo.size())) << " at a time"
              << std::endl;
    run_local(sweep, todo, options, jobs, bar);
    if (interrupted()) {
      std::cerr << "grls: interrupted; rerun the same command to resume" << std::endl;
      return 130;
    }
    return finish(sweep, quiet);
  } catch (const grl::ConfigError& e) {
    std::cerr << "grls: error: " << e.what() << std::endl;
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "grls: error: " << e.what() << std::endl;
    return 2;
  }
}
