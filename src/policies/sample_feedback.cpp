// mapping/policy/sample_feedback (manual K.14): a time-indexed state feedback controller over the
// samples of a trajectory (solver/ilqg sets them):
//   u = clip(u_k + L_k (x - x_k), output_min, output_max),  k = the last sample with t_k <= t
// (the first sample before it starts, the last one after it ends). Without samples the action is
// uniformly random within the limits.
#include <algorithm>

#include "grl/core/text.h"
#include "grl/policies/sample_feedback.h"

namespace grl {
namespace {

class SampleFeedback : public SampleFeedbackPolicy {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("output_min", "vector.action_min", "Lower action limit", Vector()).system());
    config->push_back(CRP::Vec("output_max", "vector.action_max", "Upper action limit", Vector()).system());
  }

  void configure(Configuration& config) override {
    min_ = config.get<Vector>("output_min");
    max_ = config.get<Vector>("output_max");
    if (min_.size() != max_.size())
      throw ConfigError("'output_min' and 'output_max' have different sizes", path());
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") times_.clear();
  }

  void set_samples(const std::vector<double>& times, const std::vector<Vector>& states,
                   const std::vector<Vector>& actions, const std::vector<Matrix>& gains) override {
    if (states.size() != times.size() || actions.size() != times.size() || gains.size() != times.size())
      throw ConfigError("sample_feedback needs as many states, actions and gains as times", path());
    for (size_t k = 0; k < times.size(); ++k) {
      if (min_.size() && actions[k].size() != min_.size())
        throw ConfigError("sample action has " + std::to_string(actions[k].size()) + " elements, the limits " +
                              std::to_string(min_.size()), path());
      if (gains[k].rows() != actions[k].size() || gains[k].cols() != states[k].size())
        throw ConfigError("sample gains must be actions x states", path());
    }
    times_ = times;
    states_ = states;
    actions_ = actions;
    gains_ = gains;
  }

  void act(double time, const Observation& in, Action* out) override {
    if (times_.empty()) {
      if (min_.size() == 0) throw ConfigError("sample_feedback has no samples and no action limits", path());
      out->v.resize(min_.size());
      for (Eigen::Index i = 0; i < min_.size(); ++i) out->v[i] = rng().uniform(min_[i], max_[i]);
      out->type = ActionType::kExploratory;
      return;
    }
    auto it = std::upper_bound(times_.begin(), times_.end(), time + 1e-9);
    const size_t k = it == times_.begin() ? 0 : static_cast<size_t>(it - times_.begin()) - 1;
    if (in.v.size() != states_[k].size())
      throw ConfigError("observation has " + std::to_string(in.v.size()) + " elements, the samples " +
                            std::to_string(states_[k].size()), path());
    error_ = in.v - states_[k];
    out->v = actions_[k];
    out->v.noalias() += gains_[k] * error_;
    if (min_.size()) out->v = out->v.cwiseMax(min_).cwiseMin(max_);
    out->type = ActionType::kGreedy;
  }

 private:
  Vector min_, max_, error_;
  std::vector<double> times_;
  std::vector<Vector> states_, actions_;
  std::vector<Matrix> gains_;
};

GRL_REGISTER_TYPE(SampleFeedback, "mapping/policy/sample_feedback",
                  "Policy based on state feedback controller defined over samples", "policy/sample_feedback");

}  // namespace
}  // namespace grl
