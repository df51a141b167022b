// PADA, "previous action dependent action" exploration (Cruz et al.): the next action must lie
// within `delta` (per dimension) of the previous one, which keeps the actuation smooth.
//
//   sampler/pada                     greedy and epsilon-exploratory choices both within the
//                                    constrained set
//   sampler/epsilon_pada             greedy over all actions; explorations within the set
//   sampler/pada_ornstein_ohlenbeck  the OU target (greedy action + scale n, published on
//                                    `pub_new_action`) is followed as far as the `pada` sampler's
//                                    constraint allows: the action of the constrained set nearest
//                                    to the target
//
// The constrained set of a previous action p is {a : |a_d - p_d| <= delta_d for every d}. At an
// episode start (time 0) there is no previous action and every action is allowed. The previous
// action is kept in `pub_sub_pada_state` when given, so other components can read or change it
// (an empty signal means "no previous action"). `epsilon` may be one value or one per action
// (eligible actions: r < epsilon_a with r ~ U(0, 1), then uniformly among the eligible ones).
#include "sampler_util.h"

namespace grl {
namespace {

using samplers::ActionGrid;

class PadaSampler : public Sampler {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("rand_max", "In case of multiple maximum values select a random index among them", 1)
                          .range(0, 1));
    config->push_back(CRP::Vec("epsilon", "Exploration rate (can be defined per action)", Vector::Constant(1, 0.05))
                          .range(0, 1)
                          .online());
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
    config->push_back(CRP::Vec("delta", "Delta of PADA", Vector()).min(0));
    config->push_back(CRP::Obj("pub_sub_pada_state", "signal/vector",
                               "Publisher and subscriber to the value of action of the PADA family")
                          .optional());
  }

  void configure(Configuration& config) override {
    rand_max_ = config.get<bool>("rand_max");
    epsilon_ = config.get<Vector>("epsilon");
    if (epsilon_.size() == 0) throw ConfigError("'epsilon' is empty", path());
    grid_.configure(&config.require<Discretizer>("discretizer"), path());
    delta_ = config.get<Vector>("delta");
    if (delta_.size() == 0) throw ConfigError("'delta' is empty: give the largest action change per dimension", path());
    samplers::check_per_dimension(delta_, "delta", grid_.dims(), path());
    signal_ = config.object<VectorSignal>("pub_sub_pada_state");
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("epsilon")) epsilon_ = config.get<Vector>("epsilon");
    if (config.get<std::string>("action", "") == "reset") clear_previous();
  }

  size_t sample(double time, const Vector& values, ActionType* type) override {
    grid_.check_values(values, path());
    if (time == 0) clear_previous();
    constrain();
    size_t k;
    const int64_t e = samplers::epsilon_explore(epsilon_, values.size(), explore_mask(), rng(), path());
    const size_t greedy = samplers::masked_greedy(values, greedy_mask(), rand_max_, rng());
    if (e >= 0) {
      k = static_cast<size_t>(e);
      *type = values[e] == values[static_cast<Eigen::Index>(greedy)] ? ActionType::kGreedy : ActionType::kExploratory;
    } else {
      k = greedy;
      *type = ActionType::kGreedy;
    }
    set_previous(grid_.points()[k]);
    return k;
  }

  // At the current previous action.
  void distribution(const Vector& values, Vector* dist) const override {
    Vector prev = previous_;
    if (signal_) signal_->get(&prev);
    std::vector<char> mask;
    build_mask(prev, &mask);
    samplers::epsilon_distribution(values, epsilon_, mask, greedy_unconstrained_ ? none_ : mask, rand_max_, dist);
  }

  // For pada_ornstein_ohlenbeck: the set allowed after the previous action, as a mask over the
  // discretizer's points (empty = all), and updating the previous action.
  const std::vector<char>& allowed() {
    constrain();
    return mask_;
  }
  void set_previous(const Vector& a) {
    previous_ = a;
    if (signal_) signal_->set(previous_);
  }
  void clear_previous() {
    previous_.resize(0);
    if (signal_) signal_->clear();
  }
  const ActionGrid& grid() const { return grid_; }

 protected:
  virtual const std::vector<char>& greedy_mask() const { return mask_; }
  const std::vector<char>& explore_mask() const { return mask_; }

  bool greedy_unconstrained_ = false;
  std::vector<char> none_;

 private:
  // The constrained set after `prev` (empty mask: unconstrained - no previous action, or one far
  // from every point).
  void build_mask(const Vector& prev, std::vector<char>* mask) const {
    mask->clear();
    if (prev.size() != grid_.dims()) return;
    const std::vector<Vector>& p = grid_.points();
    mask->assign(p.size(), 0);
    bool any = false;
    for (size_t k = 0; k < p.size(); ++k) {
      bool ok = true;
      for (Eigen::Index d = 0; d < prev.size() && ok; ++d) {
        const double b = samplers::at(delta_, d);
        ok = std::fabs(p[k][d] - prev[d]) <= b * (1 + 1e-12) + 1e-12;
      }
      (*mask)[k] = ok;
      any = any || ok;
    }
    if (!any) mask->clear();
  }

  void constrain() {
    if (signal_) signal_->get(&previous_);
    build_mask(previous_, &mask_);
  }

  bool rand_max_ = true;
  Vector epsilon_, delta_, previous_;
  ActionGrid grid_;
  VectorSignal* signal_ = nullptr;
  std::vector<char> mask_;
};

GRL_REGISTER_TYPE(PadaSampler, "sampler/pada", "Maximum search with a PADA random chance of non-maximums");

class EpsilonPadaSampler : public PadaSampler {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) { PadaSampler::request(role, config); }
  EpsilonPadaSampler() { greedy_unconstrained_ = true; }

 protected:
  const std::vector<char>& greedy_mask() const override { return none_; }
};

GRL_REGISTER_TYPE(EpsilonPadaSampler, "sampler/epsilon_pada",
                  "Greedy exploitation without constraints; explorations within the PADA constrained set");

class PadaOuSampler : public Sampler {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("rand_max", "In case of multiple maximum values select a random index among them", 1)
                          .range(0, 1));
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
    config->push_back(CRP::Vec("theta", "Theta parameter of Ornstein-Uhlenbeck", Vector::Constant(1, 0.15)).min(0));
    config->push_back(CRP::Vec("sigma", "Sigma parameter of Ornstein-Uhlenbeck", Vector::Constant(1, 0.3)).min(0));
    config->push_back(CRP::Vec("center", "Centering parameter of Ornstein-Uhlenbeck", Vector::Zero(1)));
    config->push_back(CRP::Obj("pub_sub_ou_state", "signal/vector",
                               "Publisher and subscriber to the value of noise (or action in the ACOU)")
                          .optional());
    config->push_back(CRP::Obj("pada", "sampler", "Pada sampler (gives the constraint and keeps the previous action)"));
    config->push_back(CRP::Obj("pub_new_action", "signal/vector", "Publisher of the signal with noise").optional());
  }

  void configure(Configuration& config) override {
    rand_max_ = config.get<bool>("rand_max");
    grid_.configure(&config.require<Discretizer>("discretizer"), path());
    pada_ = dynamic_cast<PadaSampler*>(&config.require<Sampler>("pada"));
    if (pada_ == nullptr) {
      throw ConfigError("'pada' should be a sampler/pada or sampler/epsilon_pada, found " +
                            config.require<Sampler>("pada").type_name(),
                        path());
    }
    if (pada_->grid().points().size() != grid_.points().size())
      throw ConfigError("'pada' uses a discretizer with a different number of actions", path());
    ou_.configure(config.get<Vector>("theta"), config.get<Vector>("sigma"), config.get<Vector>("center"), grid_.dims(),
                  config.object<VectorSignal>("pub_sub_ou_state"), path());
    samplers::ou_scale(grid_, ou_, &scale_);
    target_.setZero(grid_.dims());
    new_action_ = config.object<VectorSignal>("pub_new_action");
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") ou_.reset();
  }

  size_t sample(double time, const Vector& values, ActionType* type) override {
    grid_.check_values(values, path());
    if (time == 0) {
      ou_.reset();
      pada_->clear_previous();
    }
    const size_t greedy = greedy_index(values, rand_max_, rng());
    target_ = grid_.points()[greedy] + scale_.cwiseProduct(ou_.evolve(rng()));
    if (new_action_) new_action_->set(target_);
    const std::vector<char>& mask = pada_->allowed();
    const std::vector<Vector>& p = grid_.points();
    size_t k = 0;
    double best = kInf;
    for (size_t j = 0; j < p.size(); ++j) {
      if (!mask.empty() && !mask[j]) continue;
      const double d = (p[j] - target_).squaredNorm();
      if (d < best) {
        best = d;
        k = j;
      }
    }
    pada_->set_previous(p[k]);
    *type = values[static_cast<Eigen::Index>(k)] == values[static_cast<Eigen::Index>(greedy)] ? ActionType::kGreedy
                                                                                                : ActionType::kExploratory;
    return k;
  }

  void distribution(const Vector& values, Vector* dist) const override {
    samplers::masked_greedy_distribution(values, {}, rand_max_, dist);
  }

 private:
  bool rand_max_ = true;
  ActionGrid grid_;
  PadaSampler* pada_ = nullptr;
  samplers::OuProcess ou_;
  VectorSignal* new_action_ = nullptr;
  Vector scale_, target_;
};

GRL_REGISTER_TYPE(PadaOuSampler, "sampler/pada_ornstein_ohlenbeck",
                  "Ornstein-Uhlenbeck exploration and exploitation within the PADA constrained set",
                  "sampler/pada_ornstein_uhlenbeck");

}  // namespace
}  // namespace grl
