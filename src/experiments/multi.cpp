// experiment/multi: runs `instances` copies of an experiment in parallel threads.
//
// Copy i is built as its own object tree from the configuration: the prototype (the `experiment`
// parameter) takes the place of this multi experiment - as if the file had the prototype as its
// experiment - and the tree's seed is seed + i (ConfigTree::relocated). Since every object's
// random stream depends only on the tree seed, its path and the run index, copy i produces
// exactly what running that configuration alone with seed + i gives (grld -s <seed + i>),
// whatever the number of threads. Each copy is told identity "@i" (after this experiment's own
// identity, for nested multis); online_learning then writes <output>-<run>@i.txt and
// <output>@i.yaml. run() returns the element-wise mean of the copies' curves (empty if their
// lengths differ).
#include <atomic>
#include <exception>
#include <thread>

#include "grl/core/log.h"
#include "grl/core/tree.h"
#include "grl/experiments/experiment.h"

namespace grl {
namespace {

class MultiExperiment : public Experiment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("instances", "Number of experiments to run in parallel", 4).min(1));
    config->push_back(CRP::Int("threads", "Number of threads (0 = one per instance)", 0));
    config->push_back(CRP::Obj("experiment", "experiment", "Experiment to run"));
  }

  void configure(Configuration& config) override {
    const int64_t instances = config.get<int64_t>("instances");
    threads_ = config.get<int64_t>("threads");
    Experiment& prototype = config.require<Experiment>("experiment");
    if (tree() == nullptr) throw ConfigError("experiment/multi must be built from a configuration tree", path());
    for (int64_t i = 0; i < instances; ++i) {
      ConfigTree::Options options = tree()->options();
      options.seed = tree()->seed() + static_cast<uint64_t>(i);
      options.seed_given = true;
      std::unique_ptr<ConfigTree> copy;
      try {
        copy = tree()->relocated(prototype.path(), path(), options);
        copy->instantiate();
      } catch (ConfigError& e) {
        throw ConfigError("instance " + std::to_string(i) + ": " + e.what(), path());
      }
      auto* experiment = copy->get<Experiment>(path());
      if (experiment == nullptr) throw ConfigError("instance " + std::to_string(i) + " has no experiment", path());
      trees_.push_back(std::move(copy));
      instances_.push_back(experiment);
    }
    tell_identities();
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("identity")) {
      identity_ = config.get<std::string>("identity");
      tell_identities();
    }
  }

  Vector run() override {
    const size_t n = instances_.size();
    const size_t workers = threads_ > 0 ? std::min<size_t>(static_cast<size_t>(threads_), n) : n;
    std::vector<Vector> curves(n);
    std::vector<std::exception_ptr> errors(n);
    std::atomic<size_t> next{0};
    auto work = [&] {
      for (size_t i; (i = next.fetch_add(1)) < n;) {
        try {
          curves[i] = instances_[i]->run();
        } catch (...) {
          errors[i] = std::current_exception();
        }
      }
    };
    std::vector<std::thread> pool;
    for (size_t w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
    Vector mean = curves.empty() ? Vector() : curves[0];
    for (size_t i = 1; i < n; ++i) {
      if (curves[i].size() != mean.size()) return Vector();
      mean += curves[i];
    }
    if (n > 0) mean /= static_cast<double>(n);
    return mean;
  }

 private:
  void tell_identities() {
    for (size_t i = 0; i < instances_.size(); ++i)
      instances_[i]->reconfigure(Configuration{{"identity", identity_ + "@" + std::to_string(i)}});
  }

  int64_t threads_ = 0;
  std::string identity_;
  std::vector<std::unique_ptr<ConfigTree>> trees_;
  std::vector<Experiment*> instances_;
};

GRL_REGISTER_TYPE(MultiExperiment, "experiment/multi", "Run multiple experiments in parallel");

}  // namespace
}  // namespace grl
