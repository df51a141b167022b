// predictor/fqi and predictor/mbfqi (manual O.8, O.12, algorithm facts B.11): fitted Q-iteration
// over a store of the last `transitions` observed transitions.
//
// predictor/fqi: update() stores the transition; finalize() (at every episode start) counts a
// batch and every `macro_batch_size` batches (0 = never) rebuilds the Q function with up to
// `iterations` rounds: targets y = r + gamma^tau max_a Q(s', a) (r at an absorbing state) for all
// stored transitions, stopping early once no target changes by more than 0.001; the
// representation is reset before each round (reset_strategy `iteration`), once per rebuild
// (`batch`) or never, then all (s, a) -> y pairs are written with rate 1 and the representation
// is finalized (batch training). Resetting sends the representation (and what it refers to, e.g.
// a sample projector's store) the run's reset message, so it restarts from the same initial state.
// save/load write the transition store.
//
// predictor/mbfqi: a minibatch variant. Every update() stores the transition and, once
// `minibatch_size` transitions are stored, writes a minibatch of that many transitions drawn
// uniformly from the store towards their targets and finalizes (one averaged gradient step for an
// ANN). The targets of all stored transitions are recomputed from the current Q function every
// `update_interval` minibatches (a target network held as fixed targets); a new transition gets
// its target when stored.
#include <cmath>
#include <fstream>
#include <sstream>

#include "grl/core/io.h"
#include "grl/core/pause.h"
#include "grl/core/text.h"
#include "grl/discretizers/discretizer.h"
#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"

namespace grl {
namespace {

struct StoredTransition {
  Vector obs, action, next;
  double reward = 0, tau = 1;
  bool terminal = false;
};

class FittedQBase : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Double("gamma", "Discount rate", 0.97).range(0, 1));
    config->push_back(CRP::Int("transitions", "Maximum number of transitions to store", 100000).min(1));
  }

  void configure(Configuration& config) override {
    gamma_ = config.get<double>("gamma");
    capacity_ = config.get<size_t>("transitions");
    discretizer_ = &config.require<Discretizer>("discretizer");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    LoggedPredictor::configure(config);
  }

  void reconfigure(const Configuration& config) override {
    const std::string action = config.get<std::string>("action", "");
    if (action == "reset") {
      store_.clear();
      targets_.clear();
      next_ = 0;
    } else if (action == "save") {
      save(config.get<std::string>("file") + file_suffix() + ".dat");
    } else if (action == "load") {
      load(config.get<std::string>("file") + file_suffix() + ".dat");
    }
    LoggedPredictor::reconfigure(config);
  }

  size_t stored() const { return store_.size(); }

 protected:
  // Stores t; returns its slot.
  size_t store(const Transition& t) {
    size_t slot;
    if (store_.size() < capacity_) {
      slot = store_.size();
      store_.emplace_back();
      targets_.push_back(0);
    } else {
      slot = next_;
      next_ = (next_ + 1) % capacity_;
    }
    StoredTransition& s = store_[slot];
    s.obs = t.prev_obs;
    s.action = t.prev_action;
    s.next = t.obs;
    s.reward = t.reward;
    s.tau = t.tau;
    s.terminal = t.terminal;
    return slot;
  }

  double target(const StoredTransition& s) {
    if (s.terminal || s.next.size() == 0) return s.reward;
    const std::vector<Vector>& actions = discretizer_->options(s.next);
    projector_->project(s.next, actions, &projections_);
    double best = -kInf;
    for (size_t j = 0; j < actions.size(); ++j) best = std::max(best, representation_->value(projections_[j]));
    return s.reward + (s.tau == 1 ? gamma_ : std::pow(gamma_, s.tau)) * best;
  }

  void write(const StoredTransition& s, double y) {
    concatenate(s.obs, s.action, &in_);
    projector_->project(in_, &projection_);
    y_[0] = y;
    representation_->write(projection_, y_, 1.0);
  }

  void reset_representation() { representation_->reset(run()); }

  double gamma_ = 0.97;
  size_t capacity_ = 100000, next_ = 0;
  Discretizer* discretizer_ = nullptr;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  std::vector<StoredTransition> store_;
  std::vector<double> targets_;
  std::vector<Projection> projections_;
  Projection projection_;
  Vector in_, y_ = Vector::Zero(1);

 private:
  static void put(std::ostream& os, const Vector& v) {
    os << v.size();
    for (Eigen::Index i = 0; i < v.size(); ++i) os << ' ' << text::format_double(v[i]);
    os << ' ';
  }
  static Vector take(std::istream& is) {
    Eigen::Index n = 0;
    is >> n;
    Vector v(std::max<Eigen::Index>(n, 0));
    for (Eigen::Index i = 0; i < v.size(); ++i) is >> v[i];
    return v;
  }

  void save(const std::string& file) const {
    std::ostringstream os;
    os.precision(17);
    os << "grl-fqi-transitions " << type_name() << ' ' << store_.size() << ' ' << next_ << '\n';
    for (const StoredTransition& s : store_) {
      put(os, s.obs);
      put(os, s.action);
      put(os, s.next);
      os << text::format_double(s.reward) << ' ' << text::format_double(s.tau) << ' ' << (s.terminal ? 1 : 0) << '\n';
    }
    write_file_atomically(file, os.str());
  }

  void load(const std::string& file) {
    std::ifstream in(file);
    if (!in) throw ConfigError("cannot read transition store '" + file + "'", path());
    std::string magic, type;
    size_t n = 0;
    in >> magic >> type >> n >> next_;
    if (magic != "grl-fqi-transitions" || type != type_name())
      throw ConfigError("'" + file + "' is not a transition store of " + type_name(), path());
    store_.assign(n, StoredTransition());
    targets_.assign(n, 0.0);
    for (StoredTransition& s : store_) {
      s.obs = take(in);
      s.action = take(in);
      s.next = take(in);
      int terminal = 0;
      in >> s.reward >> s.tau >> terminal;
      s.terminal = terminal != 0;
    }
    if (!in) throw ConfigError("transition store '" + file + "' is truncated", path());
  }
};

class FqiPredictor : public FittedQBase {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    FittedQBase::request(role, config);
    config->push_back(CRP::Int("iterations", "Number of policy improvement rounds per episode", 10).min(1));
    config->push_back(CRP::Str("reset_strategy", "At which point to reset the representation", "iteration")
                          .options({"never", "batch", "iteration"}));
    config->push_back(CRP::Int("macro_batch_size", "Number of episodes/batches after which prediction is rebuilt", 1));
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
    config->push_back(CRP::Obj("projector", "projector.pair", "Projects observations onto critic representation space"));
    config->push_back(CRP::Obj("representation", "representation.value/action", "Value function representation"));
  }

  void configure(Configuration& config) override {
    FittedQBase::configure(config);
    iterations_ = config.get<int>("iterations");
    const std::string r = config.get<std::string>("reset_strategy");
    reset_ = r == "never" ? 0 : r == "batch" ? 1 : 2;
    macro_ = config.get<int64_t>("macro_batch_size");
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") batches_ = 0;
    FittedQBase::reconfigure(config);
  }

  void update(const Transition& t) override {
    log_transition(t);
    store(t);
  }

  void finalize() override {
    ++batches_;
    if (macro_ > 0 && batches_ % macro_ == 0 && !store_.empty()) rebuild();
  }

  // One rebuild (public for benchmarks): returns the number of rounds run.
  int rebuild() {
    if (reset_ == 1) reset_representation();
    std::vector<double>& y = targets_;
    int rounds = 0;
    for (int it = 0; it < iterations_; ++it) {
      double change = 0;
      for (size_t i = 0; i < store_.size(); ++i) {
        const double v = target(store_[i]);
        change = std::max(change, std::fabs(v - y[i]));
        y[i] = v;
      }
      if (it > 0 && change <= 0.001) break;
      if (reset_ == 2) reset_representation();
      for (size_t i = 0; i < store_.size(); ++i) write(store_[i], y[i]);
      representation_->finalize();
      ++rounds;
      inner_pause_point();  // a round is complete: the Q function may be read
    }
    return rounds;
  }

 private:
  int iterations_ = 10, reset_ = 2;
  int64_t macro_ = 1, batches_ = 0;
};

GRL_REGISTER_TYPE(FqiPredictor, "predictor/fqi", "Fitted Q-iteration predictor");

class MbfqiPredictor : public FittedQBase {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    FittedQBase::request(role, config);
    config->push_back(CRP::Int("minibatch_size", "Number of transitions to average gradient over.", 64).min(1));
    config->push_back(CRP::Int("update_interval", "Number of minibatches between target updates.", 100).min(1));
    config->push_back(CRP::Obj("discretizer", "discretizer", "Action discretizer"));
    config->push_back(CRP::Obj("projector", "projector.pair", "Projects observations onto critic representation space"));
    config->push_back(CRP::Obj("representation", "representation.value/action", "Value function representation"));
  }

  void configure(Configuration& config) override {
    FittedQBase::configure(config);
    minibatch_ = config.get<size_t>("minibatch_size");
    interval_ = config.get<int64_t>("update_interval");
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") minibatches_ = 0;
    FittedQBase::reconfigure(config);
  }

  void update(const Transition& t) override {
    log_transition(t);
    const size_t slot = store(t);
    targets_[slot] = target(store_[slot]);
    if (store_.size() < minibatch_) return;
    if (minibatches_ > 0 && minibatches_ % interval_ == 0) {
      for (size_t i = 0; i < store_.size(); ++i) targets_[i] = target(store_[i]);
    }
    for (size_t b = 0; b < minibatch_; ++b) {
      const size_t i = static_cast<size_t>(rng().integer(store_.size()));
      write(store_[i], targets_[i]);
    }
    representation_->finalize();
    ++minibatches_;
  }

 private:
  size_t minibatch_ = 64;
  int64_t interval_ = 100, minibatches_ = 0;
};

GRL_REGISTER_TYPE(MbfqiPredictor, "predictor/mbfqi", "Minibatch FQI predictor");

}  // namespace
}  // namespace grl
