// solver/vi (manual V.4): value iteration. Every solve() runs `sweeps` sweeps of full backups
// (predictor/full/*) over all points of the state discretizer, in the discretizer's order.
// `parallel` is accepted for compatibility with the reference; the representations here are not
// reentrant, so the backups always run one after the other (Gauss-Seidel order).
#include "grl/core/pause.h"
#include "grl/discretizers/discretizer.h"
#include "grl/predictors/full.h"
#include "grl/solvers/solver.h"

namespace grl {
namespace {

class ViSolver : public Solver {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("sweeps", "Number of planning sweeps before solution is returned", 1));
    config->push_back(CRP::Int("parallel", "Perform backups in parallel (requires reentrant representation)", 0)
                          .range(0, 1));
    config->push_back(CRP::Obj("discretizer", "discretizer.observation", "State space discretizer"));
    config->push_back(CRP::Obj("predictor", "predictor/full", "Predictor to iterate"));
  }

  void configure(Configuration& config) override {
    sweeps_ = config.get<int64_t>("sweeps");
    discretizer_ = &config.require<Discretizer>("discretizer");
    predictor_ = &config.require<FullPredictor>("predictor");
  }

  bool solve(const Observation& obs) override {
    for (int64_t s = 0; s < sweeps_; ++s) {
      const std::vector<Vector>& points = discretizer_->options(Vector());
      change_ = 0;
      for (const Vector& p : points) {
        change_ = std::max(change_, predictor_->backup(p));
        inner_pause_point();
      }
    }
    return true;
  }

 private:
  int64_t sweeps_ = 1;
  double change_ = 0;
  Discretizer* discretizer_ = nullptr;
  FullPredictor* predictor_ = nullptr;
};

GRL_REGISTER_TYPE(ViSolver, "solver/vi", "Value iteration solver");

}  // namespace
}  // namespace grl
