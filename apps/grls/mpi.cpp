// The MPI executor. Rank 0 keeps the queue: its main thread answers requests (polling, so that it
// does not spin on a core that a run needs) while a second thread of rank 0 executes runs like
// every other rank. A request carries the outcome of the requester's previous run, so rank 0 can
// show progress. Only rank 0's main thread calls MPI (MPI_THREAD_FUNNELED).
#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>

#include "executors.h"
#include "grl/core/errors.h"
#include "summary.h"

#ifdef GRL_SWEEP_MPI
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace grl::sweep {

#ifdef GRL_SWEEP_MPI

namespace {
constexpr int kRequestTag = 1, kReplyTag = 2;
// Request payload: outcome of the previous run.
constexpr int kNone = 0, kOk = 1, kFailed = 2;
}  // namespace

bool mpi_available() { return true; }

int run_mpi(const Sweep& sweep, const RunOptions& options, bool bar, int* argc, char*** argv) {
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  RunOptions opts = options;
  opts.executor = "mpi";
  int status = 0;
  if (rank == 0) {
    const std::vector<const Run*> todo = pending(sweep);
    std::cerr << "grls: " << sweep.expanded.size() << " runs, " << todo.size() << " to do, on "
              << size << " MPI ranks" << std::endl;
    ProgressBar progress(todo.size(), bar);
    std::atomic<size_t> next{0};
    std::atomic<size_t> failed{0};
    std::atomic<bool> local_done{false};
    std::thread local([&] {
      for (size_t i; !interrupted() && (i = next++) < todo.size();) {
        const bool ok = execute(sweep, *todo[i], opts);
        if (interrupted()) break;
        if (!ok) ++failed;
        progress.finished(ok);
      }
      local_done = true;
    });
    int remaining = size - 1;
    bool stopping = false;
    auto last_draw = std::chrono::steady_clock::now();
    while (remaining > 0 || !local_done) {
      int flag = 0;
      MPI_Status st;
      if (remaining > 0) MPI_Iprobe(MPI_ANY_SOURCE, kRequestTag, MPI_COMM_WORLD, &flag, &st);
      if (flag) {
        int outcome = kNone;
        MPI_Recv(&outcome, 1, MPI_INT, st.MPI_SOURCE, kRequestTag, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
        if (outcome != kNone) {
          progress.finished(outcome == kOk);
          if (outcome == kFailed) ++failed;
        }
        long long index = -1;
        if (!interrupted()) {
          const size_t i = next++;
          if (i < todo.size()) index = static_cast<long long>(todo[i]->index);
        }
        MPI_Send(&index, 1, MPI_LONG_LONG, st.MPI_SOURCE, kReplyTag, MPI_COMM_WORLD);
        if (index < 0) --remaining;
        continue;
      }
      if (interrupted() && !stopping) {
        stopping = true;
        interrupt();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      if (std::chrono::steady_clock::now() - last_draw > std::chrono::milliseconds(100)) {
        progress.draw();
        last_draw = std::chrono::steady_clock::now();
      }
    }
    local.join();
    progress.close(interrupted() ? "done before the interruption" : "done");
    if (!interrupted()) {
      const Summary summary = summarize(sweep);
      write_summary(sweep, summary);
      std::cerr << "grls: summary in " << sweep.results << "/summary.md" << std::endl;
    }
    status = interrupted() ? 130 : 0;
  } else {
    int outcome = kNone;
    for (;;) {
      MPI_Send(&outcome, 1, MPI_INT, 0, kRequestTag, MPI_COMM_WORLD);
      long long index = -1;
      MPI_Recv(&index, 1, MPI_LONG_LONG, 0, kReplyTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (index < 0) break;
      const bool ok = execute(sweep, sweep.expanded[static_cast<size_t>(index)], opts);
      // An interrupted run is neither; report it as nothing so that it is not counted.
      outcome = interrupted() ? kNone : ok ? kOk : kFailed;
    }
  }
  MPI_Finalize();
  return status;
}

#else

bool mpi_available() { return false; }

int run_mpi(const Sweep&, const RunOptions&, bool, int*, char***) {
  throw Error("grls was built without MPI (install libopenmpi-dev and reconfigure)");
}

#endif

}  // namespace grl::sweep
