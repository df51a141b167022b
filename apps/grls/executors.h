// The executors of a sweep. Each takes runs that are not yet complete and executes them with
// execute() (run.h); the runs' outcomes depend only on the sweep, never on the executor.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "run.h"
#include "sweep.h"

namespace grl::sweep {

// Counts finished runs and draws a one-line progress bar with the rate and the time left.
class ProgressBar {
 public:
  ProgressBar(size_t total, bool draw);
  void finished(bool ok);
  void draw();
  // Clears the bar and prints "N runs done (F failed) in T s" to stderr.
  void close(const std::string& what);

 private:
  struct State;
  std::shared_ptr<State> state_;
};

// Local processes: `jobs` runs at a time. Returns the number of failed runs.
size_t run_local(const Sweep& sweep, const std::vector<const Run*>& todo, const RunOptions& options,
                 int jobs, bool bar);

struct SlurmOptions {
  size_t chunk = 1;                  // runs per array task
  bool dry_run = false;              // print the batch script and the sbatch command only
  bool wait = false;                 // sbatch --wait, then summarize
  std::vector<std::string> sbatch;   // extra sbatch arguments
  std::string grls;                  // this executable (absolute)
  std::vector<std::string> forward;  // grls options every task repeats (--grld, --in-process, -o)
};
// The batch script of an array over `tasks` tasks (one line of `task_file` each).
std::string slurm_script(const Sweep& sweep, const SlurmOptions& options,
                         const std::string& task_file, size_t tasks, const std::string& log_dir);
// Writes the task list and the script under <results>/slurm/ and submits them (or prints them).
// Returns sbatch's exit status (0 on a dry run).
int run_slurm(const Sweep& sweep, const std::vector<const Run*>& todo, const SlurmOptions& options);
// One array task: the runs listed on line `task` of `task_file`. Returns the number failed.
size_t run_task(const Sweep& sweep, const std::string& task_file, size_t task,
                const RunOptions& options);

// MPI: every rank executes runs, taking the next one from a queue kept by rank 0; rank 0 then
// writes the summary. Returns 0 on success on every rank. Throws Error if built without MPI.
bool mpi_available();
int run_mpi(const Sweep& sweep, const RunOptions& options, bool bar, int* argc, char*** argv);

}  // namespace grl::sweep
