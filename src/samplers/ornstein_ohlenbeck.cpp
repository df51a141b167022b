// Ornstein-Uhlenbeck exploration over discrete actions (algorithm facts B.6; the type names keep
// the reference's spelling "ohlenbeck"):
//
//   sampler/ornstein_ohlenbeck          every step: n <- n + theta (center - n) + sigma N(0,1);
//                                       a = discretize(greedy action + scale n)
//   sampler/epsilon_ornstein_ohlenbeck  n evolves every step, but is applied only with
//                                       probability epsilon (else the greedy action)
//   sampler/ac_ornstein_ohlenbeck       with probability epsilon the previous action takes an OU
//                                       step, a = discretize(a_prev + theta (center - a_prev)
//                                       + scale sigma N(0,1)); else the greedy action
//
// scale = max(largest action - center, center - smallest action) per dimension, so sigma is
// relative to the action range. The noise (for AC-OU: the previous action) is reset at every
// episode start (time 0): to center, resp. to the first (greedy) action. With
// `pub_sub_ou_state` that state lives in a signal that other components may read and change.
// A choice is labelled greedy when its value equals the greedy one. distribution() reports the
// greedy distribution (the noise makes the choice depend on history, not only on the values).
#include "grl/core/component.h"
#include "sampler_util.h"

namespace grl {
namespace {

using samplers::ActionGrid;
using samplers::OuProcess;

class OuSamplerBase : public Sampler {
 public:
  static void request_ou(ConfigurationRequest* config, bool epsilon) {
    config->push_back(CRP::Int("rand_max", "In case of multiple maximum values select a random index among them", 1)
                          .range(0, 1));
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
    config->push_back(CRP::Vec("theta", "Theta parameter of Ornstein-Uhlenbeck", Vector::Constant(1, 0.15)).min(0));
    config->push_back(CRP::Vec("sigma", "Sigma parameter of Ornstein-Uhlenbeck", Vector::Constant(1, 0.3)).min(0));
    config->push_back(CRP::Vec("center", "Centering parameter of Ornstein-Uhlenbeck", Vector::Zero(1)));
    config->push_back(CRP::Obj("pub_sub_ou_state", "signal/vector",
                               "Publisher and subscriber to the value of noise (or action in the ACOU)")
                          .optional());
    if (epsilon) config->push_back(CRP::Double("epsilon", "Exploration rate", 0.05).range(0, 1).online());
  }

  void configure(Configuration& config) override {
    rand_max_ = config.get<bool>("rand_max");
    grid_.configure(&config.require<Discretizer>("discretizer"), path());
    signal_ = config.object<VectorSignal>("pub_sub_ou_state");
    // AC-OU keeps the previous action in the signal, not the noise.
    ou_.configure(config.get<Vector>("theta"), config.get<Vector>("sigma"), config.get<Vector>("center"), grid_.dims(),
                  noise_in_signal_ ? signal_ : nullptr, path());
    samplers::ou_scale(grid_, ou_, &scale_);
    target_.setZero(grid_.dims());
    if (config.has("epsilon")) epsilon_ = config.get<double>("epsilon");
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("epsilon")) epsilon_ = config.get<double>("epsilon");
    if (config.get<std::string>("action", "") == "reset") ou_.reset();
  }

  void distribution(const Vector& values, Vector* dist) const override {
    samplers::masked_greedy_distribution(values, {}, rand_max_, dist);
  }

 protected:
  // The index nearest to greedy point + scale * n, and its label.
  size_t perturbed(size_t greedy, const Vector& n, const Vector& values, ActionType* type) {
    target_ = grid_.points()[greedy] + scale_.cwiseProduct(n);
    const size_t k = grid_.discretizer->discretize(target_);
    label(k, greedy, values, type);
    return k;
  }

  static void label(size_t k, size_t greedy, const Vector& values, ActionType* type) {
    *type = values[static_cast<Eigen::Index>(k)] == values[static_cast<Eigen::Index>(greedy)]
                ? ActionType::kGreedy
                : ActionType::kExploratory;
  }

  bool rand_max_ = true, noise_in_signal_ = true;
  double epsilon_ = 0.05;
  ActionGrid grid_;
  OuProcess ou_;
  VectorSignal* signal_ = nullptr;
  Vector scale_, target_;
};

class OuSampler : public OuSamplerBase {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) { request_ou(config, false); }

  size_t sample(double time, const Vector& values, ActionType* type) override {
    grid_.check_values(values, path());
    if (time == 0) ou_.reset();
    const size_t greedy = greedy_index(values, rand_max_, rng());
    return perturbed(greedy, ou_.evolve(rng()), values, type);
  }
};

GRL_REGISTER_TYPE(OuSampler, "sampler/ornstein_ohlenbeck",
                  "Maximum search with an Ornstein-Uhlenbeck random chance of non-maximums",
                  "sampler/ornstein_uhlenbeck");

class EpsilonOuSampler : public OuSamplerBase {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) { request_ou(config, true); }

  size_t sample(double time, const Vector& values, ActionType* type) override {
    grid_.check_values(values, path());
    if (time == 0) ou_.reset();
    const Vector& n = ou_.evolve(rng());
    const bool explore = rng().uniform() < epsilon_;
    const size_t greedy = greedy_index(values, rand_max_, rng());
    if (!explore) {
      *type = ActionType::kGreedy;
      return greedy;
    }
    return perturbed(greedy, n, values, type);
  }
};

GRL_REGISTER_TYPE(EpsilonOuSampler, "sampler/epsilon_ornstein_ohlenbeck",
                  "Greedy exploitation; explorations with time-correlated Ornstein-Uhlenbeck noise",
                  "sampler/epsilon_ornstein_uhlenbeck", "sampler/epsilon_greedy_ou");

class AcOuSampler : public OuSamplerBase {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) { request_ou(config, true); }

  AcOuSampler() { noise_in_signal_ = false; }

  void reconfigure(const Configuration& config) override {
    OuSamplerBase::reconfigure(config);
    if (config.get<std::string>("action", "") == "reset") {
      previous_.resize(0);
      if (signal_) signal_->clear();
    }
  }

  size_t sample(double time, const Vector& values, ActionType* type) override {
    grid_.check_values(values, path());
    const size_t greedy = greedy_index(values, rand_max_, rng());
    size_t k = greedy;
    *type = ActionType::kGreedy;
    if (signal_) signal_->get(&previous_);
    if (time != 0 && previous_.size() == grid_.dims() && rng().uniform() < epsilon_) {
      target_ = previous_;
      for (Eigen::Index i = 0; i < target_.size(); ++i)
        target_[i] += ou_.theta(i) * (ou_.center(i) - previous_[i]) + scale_[i] * ou_.sigma(i) * rng().normal();
      k = grid_.discretizer->discretize(target_);
      label(k, greedy, values, type);
    }
    previous_ = grid_.points()[k];
    if (signal_) signal_->set(previous_);
    return k;
  }

 private:
  Vector previous_;
};

GRL_REGISTER_TYPE(AcOuSampler, "sampler/ac_ornstein_ohlenbeck",
                  "Action-correlated maximum search with an Ornstein-Uhlenbeck random chance of non-maximums",
                  "sampler/ornstein_ohlenbeck2", "sampler/ac_ornstein_uhlenbeck");

}  // namespace
}  // namespace grl
