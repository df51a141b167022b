// Executing one run of a sweep and recording its outcome in the run's directory:
//   result.yaml  written atomically when the run finished and its output was read: the run is
//                complete exactly when this file exists;
//   error.txt    written when the run failed (exit status and the end of its error output);
//   out.yaml, out-0.txt  the experiment's own output; command.txt  how to repeat the run by hand.
#pragma once

#include <string>
#include <vector>

#include "sweep.h"

namespace grl::sweep {

struct RunOptions {
  std::string grld;         // the grld executable (child-process runs)
  bool in_process = false;  // run the experiment in this process instead of a grld child
  std::string executor = "local";
};

enum class RunState { kPending, kDone, kFailed };
RunState state(const Run& run);

// The learning-curve metrics of a run's output files (<dir>/out-*.txt, episode return = 3rd
// column): `final` is the mean return of the last `fraction` of reported episodes (at least one),
// `auc` the area under the curve divided by its length (the mean over all reported episodes).
struct Metrics {
  size_t episodes = 0;
  double final = 0, auc = 0;
};
Metrics metrics_of_curve(const std::vector<double>& returns, double fraction);
// Reads the returns of every output file of a run (throws Error if there are none).
std::vector<double> read_returns(const std::string& dir);

// Runs it and writes result.yaml or error.txt. Returns true if the run completed; false if it
// failed or was interrupted (then nothing marks it complete and a rerun repeats it).
bool execute(const Sweep& sweep, const Run& run, const RunOptions& options);

// The runs not yet complete, in expansion order.
std::vector<const Run*> pending(const Sweep& sweep);

// Interruption: set by SIGINT/SIGTERM; running children are sent SIGTERM.
void install_signal_handlers();
bool interrupted();
void interrupt();

}  // namespace grl::sweep
