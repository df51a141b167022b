#include "grl/environments/regulator.h"

#include <algorithm>
#include <cmath>

#include "grl/core/text.h"

namespace grl {

void require_state_size(const Vector& state, Eigen::Index n, const char* system,
                        const std::string& path) {
  if (state.size() != n) {
    throw NumericError(path, "expected a " + std::to_string(n) + "-element " + system +
                                 " state, found " + std::to_string(state.size()) + " elements");
  }
}

void RegulatorTask::request(const std::string& role, ConfigurationRequest* config) {
  config->push_back(CRP::Vec("start", "Starting state", Vector()));
  config->push_back(CRP::Vec("goal", "Goal state", Vector()));
  config->push_back(CRP::Vec("goal_action", "Goal action (default zeros)", Vector()));
  config->push_back(CRP::Vec("stddev", "Starting state standard deviation", Vector()));
  config->push_back(CRP::Vec("q", "Q (state cost) matrix diagonal", Vector()));
  config->push_back(CRP::Vec("r", "R (action cost) matrix diagonal", Vector()));
  config->push_back(CRP::Vec("min", "Lower limit of the operating region (empty = none)", Vector()));
  config->push_back(CRP::Vec("max", "Upper limit of the operating region (empty = none)", Vector()));
  config->push_back(CRP::Vec("state_scaling", "Scaling of state errors (default ones)", Vector()));
  config->push_back(CRP::Vec("action_scaling", "Scaling of action errors (default ones)", Vector()));
  config->push_back(CRP::Str("function", "Cost function style", "quadratic")
                        .options({"quadratic", "absolute", "sqrt"}));
  config->push_back(CRP::Str("r_function", "Action cost function style", "quadratic")
                        .options({"quadratic", "absolute", "sqrt"}));
  config->push_back(CRP::Double("smoothing", "Cost function smoothing parameter", 0.01).min(0));
  config->push_back(CRP::Double("timeout", "Episode timeout", 10).min(0));
  Task::request(role, config);
}

void RegulatorTask::request_defaults(ConfigurationRequest* config, const Vector& start,
                                     const Vector& goal, const Vector& stddev, const Vector& q,
                                     const Vector& r, double timeout) {
  config->push_back(CRP::Vec("start", "Starting state", start));
  config->push_back(CRP::Vec("goal", "Goal state", goal));
  config->push_back(CRP::Vec("stddev", "Starting state standard deviation", stddev));
  config->push_back(CRP::Vec("q", "Q (state cost) matrix diagonal", q));
  config->push_back(CRP::Vec("r", "R (action cost) matrix diagonal", r));
  config->push_back(CRP::Double("timeout", "Episode timeout", timeout).min(0));
}

void RegulatorTask::require_sizes(Eigen::Index n, Eigen::Index m, const std::string& system) const {
  if (start_.size() != n || r_.size() != m) {
    throw ConfigError("the " + system + " regulator needs a " + std::to_string(n) +
                          "-element state and a " + std::to_string(m) + "-element r, found " +
                          std::to_string(start_.size()) + " and " + std::to_string(r_.size()),
                      path());
  }
}

namespace {
RegulatorTask::Cost parse_cost(const std::string& s) {
  if (s == "absolute") return RegulatorTask::Cost::kAbsolute;
  if (s == "sqrt") return RegulatorTask::Cost::kSqrt;
  return RegulatorTask::Cost::kQuadratic;
}

Vector sized(const Vector& v, Eigen::Index n, double fill, const std::string& name,
             const std::string& path) {
  if (v.size() == 0) return Vector::Constant(n, fill);
  if (v.size() == 1 && n > 1) return Vector::Constant(n, v[0]);
  if (v.size() != n) {
    throw ConfigError("'" + name + "' should have " + std::to_string(n) + " elements, found " +
                          text::format_vector(v),
                      path);
  }
  return v;
}
}  // namespace

void RegulatorTask::configure(Configuration& config) {
  start_ = config.get<Vector>("start");
  const Eigen::Index n = start_.size();
  if (n == 0) throw ConfigError("'start' must not be empty", path());
  goal_ = sized(config.get<Vector>("goal"), n, 0, "goal", path());
  stddev_ = sized(config.get<Vector>("stddev"), n, 0, "stddev", path());
  q_ = sized(config.get<Vector>("q"), n, 0, "q", path());
  state_scaling_ = sized(config.get<Vector>("state_scaling"), n, 1, "state_scaling", path());
  min_ = config.get<Vector>("min");
  max_ = config.get<Vector>("max");
  if (min_.size() && min_.size() != n) throw ConfigError("'min' should have " + std::to_string(n) + " elements", path());
  if (max_.size() && max_.size() != n) throw ConfigError("'max' should have " + std::to_string(n) + " elements", path());
  r_ = config.get<Vector>("r");
  const Eigen::Index m = r_.size();
  goal_action_ = sized(config.get<Vector>("goal_action"), m, 0, "goal_action", path());
  action_scaling_ = sized(config.get<Vector>("action_scaling"), m, 1, "action_scaling", path());
  function_ = parse_cost(config.get<std::string>("function"));
  r_function_ = parse_cost(config.get<std::string>("r_function"));
  smoothing_ = config.get<double>("smoothing");
  timeout_ = config.get<double>("timeout");
}

void RegulatorTask::start(int test, Vector* state) {
  const Eigen::Index n = start_.size();
  state->resize(n + 1);
  if (test == 1) {
    state->head(n) = start_;
  } else if (test > 1) {
    // A fixed start per test index, drawn from a private stream seeded with the index.
    Rng fixed(mix64(static_cast<uint64_t>(test)));
    for (Eigen::Index i = 0; i < n; ++i) (*state)[i] = fixed.normal(start_[i], stddev_[i]);
  } else {
    for (Eigen::Index i = 0; i < n; ++i) (*state)[i] = rng().normal(start_[i], stddev_[i]);
  }
  (*state)[n] = 0;
}

void RegulatorTask::observe(const Vector& state, Observation* obs, int* terminal) const {
  const Eigen::Index n = start_.size();
  obs->v = state.head(n);
  obs->absorbing = false;
  *terminal = regulator_terminal(state);
}

int RegulatorTask::regulator_terminal(const Vector& state) const {
  const Eigen::Index n = start_.size();
  if (state[n] > timeout_) return kTimeout;
  for (Eigen::Index i = 0; i < min_.size(); ++i)
    if (state[i] < min_[i]) return kTimeout;
  for (Eigen::Index i = 0; i < max_.size(); ++i)
    if (state[i] > max_[i]) return kTimeout;
  return kContinue;
}

namespace {
double cost(RegulatorTask::Cost f, double e, double p) {
  switch (f) {
    case RegulatorTask::Cost::kQuadratic: return 0.5 * e * e;
    case RegulatorTask::Cost::kAbsolute: return std::sqrt(e * e + p * p) - p;
    case RegulatorTask::Cost::kSqrt: return std::pow(e * e + p * p, 0.25) - std::sqrt(p);
  }
  return 0;
}
}  // namespace

double RegulatorTask::regulator_reward(const Vector& state, const Vector& action) const {
  double r = 0;
  const Eigen::Index n = start_.size(), m = std::min(r_.size(), action.size());
  // The quadratic cost (the common case) in its own loops, without the per-element choice of
  // the cost function; the same arithmetic as cost().
  if (function_ == Cost::kQuadratic) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double e = (state[i] - goal_[i]) * state_scaling_[i];
      r -= q_[i] * (0.5 * e * e);
    }
  } else {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double e = (state[i] - goal_[i]) * state_scaling_[i];
      r -= q_[i] * cost(function_, e, smoothing_);
    }
  }
  if (r_function_ == Cost::kQuadratic) {
    for (Eigen::Index i = 0; i < m; ++i) {
      const double f = (action[i] - goal_action_[i]) * action_scaling_[i];
      r -= r_[i] * (0.5 * f * f);
    }
  } else {
    for (Eigen::Index i = 0; i < m; ++i) {
      const double f = (action[i] - goal_action_[i]) * action_scaling_[i];
      r -= r_[i] * cost(r_function_, f, smoothing_);
    }
  }
  return r;
}

void RegulatorTask::evaluate(const Vector& state, const Vector& action, const Vector& next,
                             double* reward) const {
  *reward = regulator_reward(state, action);
}

bool RegulatorTask::invert(const Observation& obs, Vector* state, double time) const {
  const Eigen::Index n = start_.size();
  state->resize(n + 1);
  state->head(n) = obs.v.head(n);
  (*state)[n] = time;
  return true;
}

bool RegulatorTask::reward_hessian(const Vector& state, const Vector& action,
                                   Matrix* hessian) const {
  if (function_ != Cost::kQuadratic || r_function_ != Cost::kQuadratic) return false;
  const Eigen::Index n = start_.size(), m = r_.size();
  *hessian = Matrix::Zero(n + m, n + m);
  for (Eigen::Index i = 0; i < n; ++i)
    (*hessian)(i, i) = -q_[i] * state_scaling_[i] * state_scaling_[i];
  for (Eigen::Index i = 0; i < m; ++i)
    (*hessian)(n + i, n + i) = -r_[i] * action_scaling_[i] * action_scaling_[i];
  return true;
}

void TwoLinkRegulatorTask::configure_two_link(Configuration& config, Eigen::Index actions,
                                              const char* system, double velocity1_max,
                                              double velocity2_max, const Vector& action_min,
                                              const Vector& action_max) {
  RegulatorTask::configure(config);
  system_ = system;
  require_sizes(4, actions, system);
  provide(config, make_vector({-M_PI, -M_PI, -velocity1_max, -velocity2_max}),
          make_vector({M_PI, M_PI, velocity1_max, velocity2_max}), action_min, action_max, -1000,
          0);
}

void TwoLinkRegulatorTask::observe(const Vector& state, Observation* obs, int* terminal) const {
  require_state_size(state, 5, system_, path());
  normalize(state, &obs->v);
  obs->absorbing = false;
  *terminal = regulator_terminal(state);
}

void TwoLinkRegulatorTask::evaluate(const Vector& state, const Vector& action, const Vector& next,
                                    double* reward) const {
  normalize(state, &scratch_);
  *reward = regulator_reward(scratch_, action);
}

void TwoLinkRegulatorTask::normalize(const Vector& state, Vector* out) {
  out->resize(4);
  *out << wrap_centered(state[0]), wrap_centered(state[1]), state[2], state[3];
}

}  // namespace grl
