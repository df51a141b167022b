// Continuous policies with exploration noise (algorithm facts B.5):
//   mapping/policy/action               u = representation(projector(obs))
//   mapping/policy/parameterized/action the same, with the representation's parameters exposed
//   mapping/policy/post/noise           u = another policy's action
// Each adds per-dimension Ornstein-Uhlenbeck noise and clips to the action range:
//
//   if sigma_i != 0:  n_i <- (1 - theta_i) n_i + N(0, decay * sigma_i)
//   a_i = clip(u_i + n_i, min_i, max_i)
//
// theta = 1 (the default) is pure Gaussian noise. n is reset to 0 at every episode start (time 0),
// and decay <- max(decay * decay_rate, decay_min) there too (also before the first episode).
// `sigma` and `theta` with one element apply to every action dimension.
#include <cmath>

#include "grl/core/text.h"
#include "grl/policies/policy.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"

namespace grl {
namespace {

// The noise process shared by the three policies.
class NoiseProcess {
 public:
  static void request(ConfigurationRequest* config, bool bounds) {
    config->push_back(CRP::Vec("sigma", "Standard deviation of exploration distribution", Vector()).min(0).online());
    config->push_back(CRP::Vec("theta", "Ornstein-Uhlenbeck friction term (1=pure Gaussian noise)", Vector::Ones(1))
                          .range(0, 1));
    config->push_back(CRP::Double("decay_rate", "Multiplicative decay of sigma per episode", 1).range(0, 1));
    config->push_back(CRP::Double("decay_min", "Lower limit of the sigma decay factor", 0).range(0, 1));
    if (bounds) {
      config->push_back(CRP::Vec("output_min", "vector.action_min", "Lower limit on outputs", Vector()).system());
      config->push_back(CRP::Vec("output_max", "vector.action_max", "Upper limit on outputs", Vector()).system());
    }
  }

  void configure(const Configuration& config, const std::string& path) {
    path_ = path;
    sigma_ = config.get<Vector>("sigma");
    theta_ = config.get<Vector>("theta");
    decay_rate_ = config.get<double>("decay_rate");
    decay_min_ = config.get<double>("decay_min");
    if (config.has("output_min")) {
      min_ = config.get<Vector>("output_min");
      max_ = config.get<Vector>("output_max");
      if (min_.size() != max_.size()) {
        throw ConfigError("'output_min' has " + std::to_string(min_.size()) + " elements but 'output_max' has " +
                              std::to_string(max_.size()),
                          path);
      }
    }
    decay_ = 1;
  }

  void reconfigure(const Configuration& config) {
    if (config.has("sigma")) sigma_ = config.get<Vector>("sigma");
    if (config.get<std::string>("action", "") == "reset") decay_ = 1;
  }

  // Number of outputs when the limits fix it (0 = unknown).
  Eigen::Index bounded_size() const { return min_.size(); }

  // Adds noise to out->v in place and clips it; marks the action exploratory if noise was added.
  void apply(double time, Rng& rng, Action* out) {
    const Eigen::Index n = out->v.size();
    if (time == 0 || noise_.size() != n) {
      noise_.setZero(n);
      if (time == 0) decay_ = std::max(decay_ * decay_rate_, decay_min_);
    }
    check(sigma_, "sigma", n);
    check(theta_, "theta", n);
    if (min_.size() != 0 && min_.size() != n) {
      throw ConfigError("the action has " + std::to_string(n) + " elements but 'output_min' has " +
                            std::to_string(min_.size()),
                        path_);
    }
    bool noisy = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double s = at(sigma_, i, 0.0);
      if (s != 0) {
        const double th = at(theta_, i, 1.0);
        noise_[i] = (1 - th) * noise_[i] + rng.normal(0, decay_ * s);
        noisy = true;
      }
      double a = out->v[i] + noise_[i];
      if (min_.size()) a = std::clamp(a, min_[i], max_[i]);
      out->v[i] = a;
    }
    if (noisy) out->type = ActionType::kExploratory;
  }

 private:
  static double at(const Vector& v, Eigen::Index i, double fallback) {
    if (v.size() == 0) return fallback;
    return v.size() == 1 ? v[0] : v[i];
  }

  void check(const Vector& v, const char* name, Eigen::Index n) const {
    if (v.size() > 1 && v.size() != n) {
      throw ConfigError(std::string("'") + name + "' has " + std::to_string(v.size()) +
                            " elements but the action has " + std::to_string(n),
                        path_);
    }
  }

  std::string path_;
  Vector sigma_, theta_, min_, max_, noise_;
  double decay_rate_ = 1, decay_min_ = 0, decay_ = 1;
};

template <class Base>
class ActionPolicyT : public Base {
 public:
  void act(double time, const Observation& in, Action* out) override {
    projector_->project(in.v, &projection_);
    representation_->read(projection_, &out->v);
    out->type = ActionType::kGreedy;
    noise_.apply(time, this->rng(), out);
  }

  void reconfigure(const Configuration& config) override { noise_.reconfigure(config); }

 protected:
  void configure_action(Configuration& config) {
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    noise_.configure(config, this->path());
    if (noise_.bounded_size() && static_cast<Eigen::Index>(representation_->outputs()) != noise_.bounded_size()) {
      throw ConfigError("the representation has " + std::to_string(representation_->outputs()) +
                            " outputs but the action limits have " + std::to_string(noise_.bounded_size()) +
                            " elements",
                        this->path());
    }
  }

  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  NoiseProcess noise_;
  Projection projection_;
};

class ActionPolicy : public ActionPolicyT<Policy> {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    NoiseProcess::request(config, true);
    config->push_back(CRP::Obj("projector", "projector.observation", "Projects observations onto representation space"));
    config->push_back(CRP::Obj("representation", "representation.action", "Action representation"));
  }

  void configure(Configuration& config) override { configure_action(config); }
};

GRL_REGISTER_TYPE(ActionPolicy, "mapping/policy/action", "Policy based on a direct action representation",
                  "policy/action");

class ParameterizedActionPolicy : public ActionPolicyT<ParameterizedPolicy> {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    NoiseProcess::request(config, true);
    config->push_back(CRP::Obj("projector", "projector.observation", "Projects observations onto representation space"));
    config->push_back(CRP::Obj("representation", "representation/parameterized.action", "Action representation"));
  }

  void configure(Configuration& config) override {
    configure_action(config);
    parameterized_ = &config.require<ParameterizedRepresentation>("representation");
  }

  size_t size() const override { return parameterized_->size(); }
  Vector params() const override { return parameterized_->params(); }
  void set_params(const Vector& params) override {
    if (params.size() != static_cast<Eigen::Index>(size())) {
      throw ConfigError("expected " + std::to_string(size()) + " parameters, found " + std::to_string(params.size()),
                        path());
    }
    parameterized_->set_params(params);
  }

 private:
  ParameterizedRepresentation* parameterized_ = nullptr;
};

GRL_REGISTER_TYPE(ParameterizedActionPolicy, "mapping/policy/parameterized/action",
                  "Parameterized policy based on a direct action representation",
                  "policy/parameterized/action", "policy/action/deterministic",
                  "policy/parameterized/continuous");

class PostNoisePolicy : public Policy {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    NoiseProcess::request(config, true);
    config->push_back(CRP::Obj("policy", "mapping/policy", "Policy to inject noise into"));
  }

  void configure(Configuration& config) override {
    policy_ = &config.require<Policy>("policy");
    noise_.configure(config, path());
  }

  void reconfigure(const Configuration& config) override { noise_.reconfigure(config); }

  void act(double time, const Observation& in, Action* out) override {
    policy_->act(time, in, out);
    noise_.apply(time, rng(), out);
  }

 private:
  Policy* policy_ = nullptr;
  NoiseProcess noise_;
};

GRL_REGISTER_TYPE(PostNoisePolicy, "mapping/policy/post/noise", "Postprocesses policy output by injecting noise",
                  "policy/post/noise");

}  // namespace
}  // namespace grl
