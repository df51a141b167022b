// Q-value policies (algorithm facts B.6): read Q(s, a) for every discrete action and choose.
//   mapping/policy/value/q          a sampler chooses among all actions
//   mapping/policy/value/q/bounded  the sampler chooses among the actions within `bound` of the
//                                   previous action (all actions at an episode start)
//   mapping/policy/value/q/ucb      UCB1: argmax Q(s,a) + uc_p sqrt(ln N(s) / n(s,a)), with the
//                                   visit counts n(s,a) kept in `visit_representation` (the policy
//                                   adds 1 to the chosen action's count whenever it acts) and
//                                   N(s) = sum_a n(s,a); unvisited actions come first.
#include <cmath>

#include "grl/core/text.h"
#include "grl/discretizers/discretizer.h"
#include "grl/policies/policy.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"
#include "grl/samplers/sampler.h"

namespace grl {
namespace {

class QPolicyBase : public ValuePolicy {
 public:
  static void request_q(ConfigurationRequest* config, bool sampler) {
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
    config->push_back(CRP::Obj("projector", "projector.pair", "Projects observation-action pairs onto representation space"));
    config->push_back(CRP::Obj("representation", "representation.value/action", "Action-value representation"));
    if (sampler) config->push_back(CRP::Obj("sampler", "sampler", "Samples actions from action-values"));
  }

  void configure(Configuration& config) override {
    discretizer_ = &config.require<Discretizer>("discretizer");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    if (config.has("sampler")) sampler_ = &config.require<Sampler>("sampler");
  }

  void values(const Observation& in, Vector* out) override {
    const std::vector<Vector>& actions = discretizer_->options(in.v);
    projector_->project(in.v, actions, &projections_);
    if (out->size() != static_cast<Eigen::Index>(actions.size()))
      out->resize(static_cast<Eigen::Index>(actions.size()));
    representation_->values(projections_.data(), actions.size(), out->data());
  }

  void distribution(const Observation& in, Vector* out) override {
    values(in, &values_);
    sampler_->distribution(values_, out);
  }

  const std::vector<Vector>& actions(const Observation& in) override { return discretizer_->options(in.v); }

  void chosen_read(Transition::ValueRead* out) const override { *out = chosen_; }

 protected:
  // After act() chose action k from values_, read at the representation's version `version`:
  // Q(s, a_k) for a predictor to reuse, if the projector's batch gives what a single
  // projection of (s, a_k) would.
  void remember(size_t k, uint64_t version) {
    if (version != 0 && projector_->pure())
      chosen_ = {projector_, representation_, version, values_[static_cast<Eigen::Index>(k)]};
    else
      chosen_ = {};
  }

  Discretizer* discretizer_ = nullptr;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Sampler* sampler_ = nullptr;
  std::vector<Projection> projections_;
  Vector values_;
  Transition::ValueRead chosen_;
};

class QPolicy : public QPolicyBase {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) { request_q(config, true); }

  void act(double time, const Observation& in, Action* out) override {
    values(in, &values_);
    const uint64_t version = representation_->version();
    const std::vector<Vector>& actions = discretizer_->options(in.v);
    ActionType type = ActionType::kUndefined;
    const size_t k = sampler_->sample(time, values_, &type);
    out->v = actions[k];
    out->type = type;
    remember(k, version);
  }
};

GRL_REGISTER_TYPE(QPolicy, "mapping/policy/value/q", "Q-value based policy",
                  "mapping/policy/discrete/value/q", "mapping/policy/discrete/q", "policy/discrete/q",
                  "policy/discrete/value/q", "policy/q");

class BoundedQPolicy : public QPolicyBase {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("bound", "Maximum action delta", Vector()).min(0));
    request_q(config, true);
  }

  void configure(Configuration& config) override {
    QPolicyBase::configure(config);
    bound_ = config.get<Vector>("bound");
    if (bound_.size() == 0) throw ConfigError("'bound' is empty: give the largest action change per dimension", path());
    // One value buffer per subset size, so that acting does not allocate when the size changes.
    const size_t n = discretizer_->size();
    sub_values_.resize(n + 1);
    sub_dist_.resize(n + 1);
    if (n <= 256) {
      for (size_t m = 1; m <= n; ++m) {
        sub_values_[m].resize(static_cast<Eigen::Index>(m));
        sub_dist_[m].resize(static_cast<Eigen::Index>(m));
      }
    }
    allowed_.reserve(n);
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") has_prev_ = false;
  }

  void act(double time, const Observation& in, Action* out) override {
    if (time == 0) has_prev_ = false;
    values(in, &values_);
    const uint64_t version = representation_->version();
    const std::vector<Vector>& actions = discretizer_->options(in.v);
    ActionType type = ActionType::kUndefined;
    size_t k;
    if (allowed(actions)) {
      k = allowed_[sampler_->sample(time, subset(), &type)];
    } else {
      k = sampler_->sample(time, values_, &type);
    }
    out->v = actions[k];
    out->type = type;
    prev_ = actions[k];
    has_prev_ = true;
    remember(k, version);
  }

  void distribution(const Observation& in, Vector* out) override {
    values(in, &values_);
    const std::vector<Vector>& actions = discretizer_->options(in.v);
    if (!allowed(actions)) {
      sampler_->distribution(values_, out);
      return;
    }
    Vector& dist = buffer(&sub_dist_, allowed_.size());
    sampler_->distribution(subset(), &dist);
    out->setZero(values_.size());
    for (size_t j = 0; j < allowed_.size(); ++j)
      (*out)[static_cast<Eigen::Index>(allowed_[j])] = dist[static_cast<Eigen::Index>(j)];
  }

 private:
  static Vector& buffer(std::vector<Vector>* buffers, size_t m) {
    if (buffers->size() <= m) buffers->resize(m + 1);
    Vector& v = (*buffers)[m];
    if (v.size() != static_cast<Eigen::Index>(m)) v.resize(static_cast<Eigen::Index>(m));
    return v;
  }

  // The values of the allowed actions.
  const Vector& subset() {
    Vector& v = buffer(&sub_values_, allowed_.size());
    for (size_t j = 0; j < allowed_.size(); ++j)
      v[static_cast<Eigen::Index>(j)] = values_[static_cast<Eigen::Index>(allowed_[j])];
    return v;
  }

  // Fills allowed_ with the actions within bound of the previous one; false if unconstrained.
  bool allowed(const std::vector<Vector>& actions) {
    if (!has_prev_) return false;
    if (bound_.size() != 1 && bound_.size() != prev_.size()) {
      throw ConfigError("'bound' has " + std::to_string(bound_.size()) + " elements but actions have " +
                            std::to_string(prev_.size()),
                        path());
    }
    allowed_.clear();
    for (size_t k = 0; k < actions.size(); ++k) {
      const Vector& a = actions[k];
      if (a.size() != prev_.size()) continue;
      bool ok = true;
      for (Eigen::Index d = 0; d < a.size() && ok; ++d) {
        const double b = bound_.size() == 1 ? bound_[0] : bound_[d];
        ok = std::fabs(a[d] - prev_[d]) <= b * (1 + 1e-12) + 1e-12;
      }
      if (ok) allowed_.push_back(k);
    }
    return !allowed_.empty();
  }

  Vector bound_, prev_;
  std::vector<Vector> sub_values_, sub_dist_;
  std::vector<size_t> allowed_;
  bool has_prev_ = false;
};

GRL_REGISTER_TYPE(BoundedQPolicy, "mapping/policy/value/q/bounded", "Q-value based policy with bounded action deltas",
                  "mapping/policy/discrete/value/q/bounded", "policy/discrete/q/bounded");

class UcbQPolicy : public QPolicyBase {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    request_q(config, false);
    config->push_back(CRP::Obj("visit_representation", "representation.value/action", "Visit count representation"));
    config->push_back(CRP::Double("uc_p", "UCB1 exploration term", 1).min(0).online());
  }

  void configure(Configuration& config) override {
    QPolicyBase::configure(config);
    visits_ = &config.require<Representation>("visit_representation");
    uc_p_ = config.get<double>("uc_p");
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("uc_p")) uc_p_ = config.get<double>("uc_p");
  }

  void act(double time, const Observation& in, Action* out) override {
    const size_t k = choose(in);
    const std::vector<Vector>& actions = discretizer_->options(in.v);
    out->v = actions[k];
    out->type = values_[static_cast<Eigen::Index>(k)] == values_.maxCoeff() ? ActionType::kGreedy
                                                                              : ActionType::kExploratory;
    visits_->update(projections_[k], 1.0);
  }

  // Deterministic in the UCB scores (random among exact ties).
  void distribution(const Observation& in, Vector* out) override {
    choose(in);
    const double best = scores_.maxCoeff();
    out->setZero(scores_.size());
    const double ties = static_cast<double>((scores_.array() == best).count());
    for (Eigen::Index k = 0; k < scores_.size(); ++k)
      if (scores_[k] == best) (*out)[k] = 1 / ties;
  }

 private:
  size_t choose(const Observation& in) {
    values(in, &values_);
    const Eigen::Index n = values_.size();
    if (counts_.size() != n) counts_.resize(n);
    double total = 0;
    for (Eigen::Index k = 0; k < n; ++k) {
      counts_[k] = std::max(0.0, visits_->value(projections_[static_cast<size_t>(k)]));
      total += counts_[k];
    }
    const double log_total = total > 1 ? std::log(total) : 0.0;
    scores_ = values_;
    for (Eigen::Index k = 0; k < n; ++k)
      scores_[k] = counts_[k] > 0 ? values_[k] + uc_p_ * std::sqrt(log_total / counts_[k]) : kInf;
    return greedy_index(scores_, true, rng());
  }

  Representation* visits_ = nullptr;
  double uc_p_ = 1;
  Vector counts_, scores_;
};

GRL_REGISTER_TYPE(UcbQPolicy, "mapping/policy/value/q/ucb", "UCB1 policy",
                  "mapping/policy/discrete/value/ucb", "policy/discrete/q/ucb");

}  // namespace
}  // namespace grl
