// mapping/policy/parameterized/state_feedback (algorithm facts B.11, LQR):
//
//   u_o = operating_action_o + sum_i L_oi (operating_state_i - x_i),   a = clip(u, min, max)
//
// with `gains` in the manual's layout [in1_out1, ..., in1_outM, ..., inN_out1, ..., inN_outM]
// (L_oi = gains[i*M + o]). As in the reference, a controller whose gains are all zero (e.g. before
// a solver has produced any) outputs uniform random actions in [output_min, output_max] when both
// limits are finite.
#include <cmath>

#include "grl/core/text.h"
#include "grl/policies/policy.h"

namespace grl {
namespace {

class StateFeedback : public StateFeedbackPolicy {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("operating_state", "Operating state around which gains are defined", Vector()));
    config->push_back(CRP::Vec("operating_action", "Operating action around which gains are defined", Vector()));
    config->push_back(CRP::Vec("gains", "Gains ([in1_out1, ..., in1_outN, ..., inN_out1, ..., inN_outN])", Vector())
                          .online());
    config->push_back(CRP::Vec("output_min", "vector.action_min", "Lower action limit", Vector()).system());
    config->push_back(CRP::Vec("output_max", "vector.action_max", "Upper action limit", Vector()).system());
  }

  void configure(Configuration& config) override {
    x0_ = config.get<Vector>("operating_state");
    u0_ = config.get<Vector>("operating_action");
    min_ = config.get<Vector>("output_min");
    max_ = config.get<Vector>("output_max");
    if (x0_.size() == 0) throw ConfigError("'operating_state' is empty: give one value per input", path());
    if (u0_.size() == 0) throw ConfigError("'operating_action' is empty: give one value per output", path());
    check_limit(min_, "output_min");
    check_limit(max_, "output_max");
    set_params(config.get<Vector>("gains"));
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("gains")) set_params(config.get<Vector>("gains"));
  }

  size_t size() const override { return static_cast<size_t>(x0_.size() * u0_.size()); }

  Vector params() const override {
    Vector v(x0_.size() * u0_.size());
    for (Eigen::Index i = 0; i < x0_.size(); ++i)
      for (Eigen::Index o = 0; o < u0_.size(); ++o) v[i * u0_.size() + o] = gains_(o, i);
    return v;
  }

  void set_params(const Vector& params) override {
    const Eigen::Index n = x0_.size(), m = u0_.size();
    if (params.size() != n * m) {
      throw ConfigError("'gains' should have inputs x outputs = " + std::to_string(n * m) + " elements, found " +
                            std::to_string(params.size()) + " (" + text::format_vector(params) + ")",
                        path());
    }
    gains_.resize(m, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index o = 0; o < m; ++o) gains_(o, i) = params[i * m + o];
  }

  void set_operating_point(const Vector& state, const Vector& action, const Matrix& gains) override {
    if (gains.rows() != action.size() || gains.cols() != state.size()) {
      throw ConfigError("gains should be " + std::to_string(action.size()) + "x" + std::to_string(state.size()) +
                            ", found " + std::to_string(gains.rows()) + "x" + std::to_string(gains.cols()),
                        path());
    }
    x0_ = state;
    u0_ = action;
    gains_ = gains;
    check_limit(min_, "output_min");
    check_limit(max_, "output_max");
  }

  void act(double time, const Observation& in, Action* out) override {
    if (in.v.size() != x0_.size()) {
      throw ConfigError("the controller has " + std::to_string(x0_.size()) + " inputs but the observation has " +
                            std::to_string(in.v.size()) + " elements",
                        path());
    }
    const Eigen::Index m = u0_.size();
    if (out->v.size() != m) out->v.resize(m);
    const bool limited = min_.size() == m && max_.size() == m && min_.allFinite() && max_.allFinite();
    if (limited && (gains_.array() == 0).all()) {
      for (Eigen::Index o = 0; o < m; ++o) out->v[o] = rng().uniform(min_[o], max_[o]);
      out->type = ActionType::kExploratory;
      return;
    }
    error_ = x0_ - in.v;
    out->v.noalias() = gains_ * error_;
    out->v += u0_;
    if (min_.size()) out->v = out->v.cwiseMax(min_);
    if (max_.size()) out->v = out->v.cwiseMin(max_);
    out->type = ActionType::kGreedy;
  }

 private:
  void check_limit(const Vector& v, const char* name) const {
    if (v.size() != 0 && v.size() != u0_.size()) {
      throw ConfigError(std::string("'") + name + "' has " + std::to_string(v.size()) + " elements but there are " +
                            std::to_string(u0_.size()) + " outputs",
                        path());
    }
  }

  Vector x0_, u0_, min_, max_, error_;
  Matrix gains_;
};

GRL_REGISTER_TYPE(StateFeedback, "mapping/policy/parameterized/state_feedback",
                  "Parameterized policy based on a state feedback controller",
                  "policy/parameterized/state_feedback");

}  // namespace
}  // namespace grl
