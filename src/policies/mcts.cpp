// mapping/policy/mcts and mapping/policy/uct (manual K.7, K.15, algorithm facts B.11): Monte-Carlo
// tree search through an observation model over the discretized actions.
//
// The tree is cleared at the start of an episode (time 0). Later, if the best child of the root
// predicted a state within 0.05 (max-abs) of the actual observation, that child becomes the root
// and its subtree is kept. Each search iteration
// * descends from the root for at most `horizon` levels: a node that is not fully expanded expands
//   one untried action by a model step (the first one at random, then the next ones cyclically;
//   in order for more than 64 actions); a fully expanded node selects a child: mcts with
//   probability epsilon a random child, else the one with the highest mean return; uct
//   argmax q/n_a + 2 epsilon sqrt(ln N / n_a) (epsilon acts as the exploration constant);
// * rolls out uniformly random actions from the new leaf for the remaining horizon - depth steps,
//   summing gamma^t r (a failed model prediction costs -100 per remaining step);
// * backs up along the path: R <- r_node + gamma^tau_node R, q += R, visits += 1.
// The action is the root's child with the best mean return (no exploration); random without one.
//
// The search runs for `budget` seconds of wall-clock time per decision, as in the reference, or -
// deterministically - for exactly `iterations` search iterations when that is positive.
#include <chrono>
#include <cmath>

#include "grl/discretizers/discretizer.h"
#include "grl/observation_models/observation_model.h"
#include "grl/policies/policy.h"

namespace grl {
namespace {

class TreeSearchPolicy : public Policy {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("model", "observation_model", "Observation model used for planning"));
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
    config->push_back(CRP::Double("gamma", "Discount rate", 1.0).range(0, 1));
    config->push_back(CRP::Double("epsilon", "Exploration rate", 0.05).min(0));
    config->push_back(CRP::Int("horizon", "Planning horizon", 100).min(1));
    config->push_back(CRP::Double("budget", "Computational budget", 0.05).min(0));
    config->push_back(CRP::Int("iterations", "Search iterations per decision (0 = use the time budget)", 0));
  }

  void configure(Configuration& config) override {
    model_ = &config.require<ObservationModel>("model");
    discretizer_ = &config.require<Discretizer>("discretizer");
    gamma_ = config.get<double>("gamma");
    epsilon_ = config.get<double>("epsilon");
    horizon_ = config.get<int>("horizon");
    budget_ = config.get<double>("budget");
    iterations_ = config.get<int64_t>("iterations");
    if (iterations_ == 0 && budget_ <= 0)
      throw ConfigError("give a positive 'budget' (seconds) or a positive number of 'iterations'", path());
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") clear();
  }

  void act(double time, const Observation& in, Action* out) override {
    actions_ = discretizer_->options(in.v);
    const int na = static_cast<int>(actions_.size());
    if (na == 0) throw ConfigError("the discretizer offers no actions", path());
    if (na != actions_count_) {
      actions_count_ = na;
      clear();
    }
    if (time == 0 || root_ < 0 || !reroot(in.v)) {
      clear();
      root_ = add_node(-1, -1);
      nodes_[root_].obs = in.v;
    }
    if (iterations_ > 0) {
      for (int64_t i = 0; i < iterations_; ++i) iterate();
    } else {
      const auto end = Clock::now() + std::chrono::duration<double>(budget_);
      do {
        iterate();
      } while (Clock::now() < end);
    }
    const int best = best_child(root_);
    if (best < 0) {
      out->v = actions_[static_cast<size_t>(rng().integer(static_cast<uint64_t>(na)))];
      out->type = ActionType::kExploratory;
      return;
    }
    out->v = actions_[static_cast<size_t>(nodes_[best].action)];
    out->type = ActionType::kGreedy;
  }

  // Number of nodes in the current tree (for tests and benchmarks).
  size_t nodes() const { return count_; }

 protected:
  virtual int select(int node) = 0;

  struct Node {
    Vector obs;
    double reward = 0, tau = 1, q = 0;
    int terminal = 0, action = -1, parent = -1, expanded = 0, next = 0;
    int64_t visits = 0;
    bool failed = false;
  };
  using Clock = std::chrono::steady_clock;

  int child(int node, int k) const { return children_[static_cast<size_t>(node) * actions_count_ + k]; }

  double mean(int node) const {
    const Node& n = nodes_[node];
    return n.visits ? n.q / static_cast<double>(n.visits) : -kInf;
  }

  int best_child(int node) const {
    int best = -1;
    double value = -kInf;
    for (int k = 0; k < actions_count_; ++k) {
      const int c = child(node, k);
      if (c >= 0 && nodes_[c].visits > 0 && (best < 0 || mean(c) > value)) {
        best = c;
        value = mean(c);
      }
    }
    return best;
  }

  std::vector<Node> nodes_;
  std::vector<int> children_;
  size_t count_ = 0;
  int root_ = -1, actions_count_ = 0;
  double epsilon_ = 0.05;

 private:
  void clear() {
    count_ = 0;
    root_ = -1;
  }

  int add_node(int parent, int action) {
    if (count_ == nodes_.size()) nodes_.emplace_back();
    const int id = static_cast<int>(count_++);
    Node& n = nodes_[id];
    n.reward = 0;
    n.tau = 1;
    n.q = 0;
    n.terminal = 0;
    n.action = action;
    n.parent = parent;
    n.expanded = 0;
    n.next = 0;
    n.visits = 0;
    n.failed = false;
    const size_t need = count_ * static_cast<size_t>(actions_count_);
    if (children_.size() < need) children_.resize(need, -1);
    std::fill(children_.begin() + static_cast<std::ptrdiff_t>(id) * actions_count_,
              children_.begin() + static_cast<std::ptrdiff_t>(id + 1) * actions_count_, -1);
    return id;
  }

  bool reroot(const Vector& obs) {
    const int best = best_child(root_);
    if (best < 0 || nodes_[best].obs.size() != obs.size()) return false;
    if ((nodes_[best].obs - obs).cwiseAbs().maxCoeff() > 0.05) return false;
    root_ = best;
    nodes_[root_].parent = -1;
    nodes_[root_].obs = obs;
    return true;
  }

  // Expands the next untried action of `node`; returns the new child.
  int expand(int node) {
    int k;
    if (nodes_[node].expanded == 0 && actions_count_ <= 64) {
      k = static_cast<int>(rng().integer(static_cast<uint64_t>(actions_count_)));
    } else {
      k = nodes_[node].next;
    }
    nodes_[node].next = (k + 1) % actions_count_;
    nodes_[node].expanded++;
    const int c = add_node(node, k);  // may reallocate nodes_
    children_[static_cast<size_t>(node) * actions_count_ + k] = c;
    observation_.v = nodes_[node].obs;
    double reward = 0;
    int terminal = 0;
    const double tau = model_->step(observation_, actions_[static_cast<size_t>(k)], &next_, &reward, &terminal);
    Node& n = nodes_[c];
    n.failed = next_.v.size() == 0;
    n.obs = next_.v;
    n.reward = n.failed ? -100 : reward;
    n.tau = n.failed ? 1 : tau;
    n.terminal = terminal;
    return c;
  }

  void iterate() {
    path_.clear();
    int node = root_;
    path_.push_back(node);
    int depth = 0;
    while (depth < horizon_) {
      const Node& n = nodes_[node];
      if (n.failed || n.terminal == 2) break;
      if (n.expanded < actions_count_) {
        node = expand(node);
        path_.push_back(node);
        ++depth;
        break;
      }
      node = select(node);
      path_.push_back(node);
      ++depth;
    }
    double ret = rollout(node, horizon_ - depth);
    for (auto it = path_.rbegin(); it != path_.rend(); ++it) {
      Node& n = nodes_[*it];
      if (*it != root_) ret = n.reward + std::pow(gamma_, n.tau) * ret;
      n.q += ret;
      n.visits++;
    }
  }

  double rollout(int leaf, int steps) {
    const Node& n = nodes_[leaf];
    if (n.failed) return -100.0 * steps;
    if (n.terminal == 2 || steps <= 0) return 0;
    observation_.v = n.obs;
    double total = 0, discount = 1;
    for (int t = 0; t < steps; ++t) {
      const size_t k = static_cast<size_t>(rng().integer(static_cast<uint64_t>(actions_count_)));
      double reward = 0;
      int terminal = 0;
      const double tau = model_->step(observation_, actions_[k], &next_, &reward, &terminal);
      if (next_.v.size() == 0) {
        for (int r = t; r < steps; ++r) {
          total += discount * -100.0;
          discount *= gamma_;
        }
        return total;
      }
      total += discount * reward;
      discount *= std::pow(gamma_, tau);
      if (terminal == 2) break;
      observation_.v.swap(next_.v);
    }
    return total;
  }

  ObservationModel* model_ = nullptr;
  Discretizer* discretizer_ = nullptr;
  double gamma_ = 1, budget_ = 0.05;
  int horizon_ = 100;
  int64_t iterations_ = 0;
  std::vector<Vector> actions_;
  std::vector<int> path_;
  Observation observation_, next_;
};

class MctsPolicy : public TreeSearchPolicy {
 protected:
  int select(int node) override {
    if (rng().uniform() < epsilon_) {
      return child(node, static_cast<int>(rng().integer(static_cast<uint64_t>(actions_count_))));
    }
    int best = -1;
    double value = -kInf;
    for (int k = 0; k < actions_count_; ++k) {
      const int c = child(node, k);
      const double v = mean(c);
      if (best < 0 || v > value) {
        best = c;
        value = v;
      }
    }
    return best;
  }
};

GRL_REGISTER_TYPE(MctsPolicy, "mapping/policy/mcts", "Monte-Carlo Tree Search policy", "policy/mcts");

class UctPolicy : public TreeSearchPolicy {
 protected:
  int select(int node) override {
    const double log_n = std::log(static_cast<double>(std::max<int64_t>(1, nodes_[node].visits)));
    int best = -1;
    double value = -kInf;
    for (int k = 0; k < actions_count_; ++k) {
      const int c = child(node, k);
      const double n = static_cast<double>(std::max<int64_t>(1, nodes_[c].visits));
      const double v = nodes_[c].q / n + 2 * epsilon_ * std::sqrt(log_n / n);
      if (best < 0 || v > value) {
        best = c;
        value = v;
      }
    }
    return best;
  }
};

GRL_REGISTER_TYPE(UctPolicy, "mapping/policy/uct", "Monte-Carlo Tree Search policy using UCB1 action selection",
                  "policy/uct");

}  // namespace
}  // namespace grl
