// The "simplest walker" of Garcia et al. (environment facts, section 9): model/compass_walker,
// sandbox_model/compass_walker and the tasks task/compass_walker/{walk, vref, vrefu}.
//
// Dimensionless equations: theta'' = sin(theta - gamma),
// phi'' = sin(phi) (theta'^2 - cos(theta - gamma)) + theta'' + u, with heel strikes located by a
// false-position search and the impact map of the paper.
#include <cmath>
#include <type_traits>

#include "grl/core/component.h"
#include "grl/environments/environment.h"
#include "grl/environments/regulator.h"
#include "grl/environments/sandbox.h"
#include "grl/misc/exporter.h"

namespace grl {
namespace {

// Layout of the full compass walker state.
enum : int {
  kTheta = 0,
  kPhi,
  kThetaD,
  kPhiD,
  kStanceChanged,
  kStanceFootX,
  kLastHipX,
  kHipVelocity,
  kStepDistance,
  kTime,
  kTimeoutElement,
  kStateSize
};

struct Walker {
  double theta, phi, thetad, phid;
};

class CompassWalkerSim {
 public:
  void set(double control_step, int integration_steps, double slope) {
    control_step_us_ = static_cast<int64_t>(std::floor((control_step + 0.5e-6) * 1e6));
    steps_ = integration_steps;
    slope_ = slope;
  }
  double control_step() const { return static_cast<double>(control_step_us_) * 1e-6; }

  static double hip_x(const Walker& w, double foot_x) { return foot_x - std::sin(w.theta); }
  static double swing_foot_x(const Walker& w, double foot_x) {
    return hip_x(w, foot_x) + std::sin(w.theta - w.phi);
  }
  static double swing_foot_y(const Walker& w) {
    return std::cos(w.theta) - std::cos(w.theta - w.phi);
  }

  // One control step from `state` (11 elements) into `next`. `observer` (may be null) is called
  // after every integration sub-step with the sub-step's state.
  template <class Observer>
  void step(const Vector& state, double u, Vector* next, bool average_velocity,
            Observer&& observer) const {
    *next = state;
    Vector& s = *next;
    Walker w{state[kTheta], state[kPhi], state[kThetaD], state[kPhiD]};
    double foot_x = state[kStanceFootX];
    const double hip_start = hip_x(w, foot_x);
    const double dt = control_step() / steps_;
    bool changed = false;
    for (int i = 0; i < steps_; ++i) {
      const Walker before = w;
      w = rk4(before, u, dt);
      wrap(&w);
      const double y0 = swing_foot_y(before), y1 = swing_foot_y(w);
      if (y0 >= 0 && y1 < 0 && std::signbit(before.phi) == std::signbit(w.phi) && w.thetad < 0 &&
          w.phi < 0) {
        double t_hit = 0;
        const Walker hit = locate_strike(before, y0, y1, u, dt, &t_hit);
        const double new_foot = swing_foot_x(hit, foot_x);
        s[kStepDistance] = new_foot - foot_x;
        foot_x = new_foot;
        const double c2 = std::cos(2 * hit.theta);
        w.phid = hit.thetad * c2 * (1 - c2);
        w.thetad = hit.thetad * c2;
        w.theta = -hit.theta;
        w.phi = -2 * hit.theta;
        if (dt - t_hit > 0) {
          w = rk4(w, u, dt - t_hit);
          wrap(&w);
        }
        changed = true;
      }
      if constexpr (!std::is_same_v<std::decay_t<Observer>, std::nullptr_t>) {
        write(w, foot_x, hip_start, changed, state, &s, average_velocity, (i + 1) * dt);
        observer(s);
      }
    }
    write(w, foot_x, hip_start, changed, state, &s, average_velocity, control_step());
    const int64_t t_us = static_cast<int64_t>(std::llround(state[kTime] * 1e6)) + control_step_us_;
    s[kTime] = static_cast<double>(t_us) * 1e-6;
  }

 private:
  void write(const Walker& w, double foot_x, double hip_start, bool changed, const Vector& state,
             Vector* out, bool average_velocity, double elapsed) const {
    Vector& s = *out;
    s[kTheta] = w.theta;
    s[kPhi] = w.phi;
    s[kThetaD] = w.thetad;
    s[kPhiD] = w.phid;
    s[kStanceChanged] = changed ? 1 : 0;
    s[kStanceFootX] = foot_x;
    s[kLastHipX] = hip_start;
    s[kHipVelocity] =
        average_velocity ? (hip_x(w, foot_x) - hip_start) / elapsed : -w.thetad * std::cos(w.theta);
    s[kTime] = state[kTime] + elapsed;
  }

  Walker deriv(const Walker& w, double u) const {
    const double tdd = std::sin(w.theta - slope_);
    return {w.thetad, w.phid, tdd,
            std::sin(w.phi) * (w.thetad * w.thetad - std::cos(w.theta - slope_)) + tdd + u};
  }
  static Walker add(const Walker& a, const Walker& k, double f) {
    return {a.theta + f * k.theta, a.phi + f * k.phi, a.thetad + f * k.thetad, a.phid + f * k.phid};
  }
  Walker rk4(const Walker& w, double u, double h) const {
    const Walker k1 = deriv(w, u);
    const Walker k2 = deriv(add(w, k1, h / 2), u);
    const Walker k3 = deriv(add(w, k2, h / 2), u);
    const Walker k4 = deriv(add(w, k3, h), u);
    return {w.theta + h * (k1.theta + 2 * k2.theta + 2 * k3.theta + k4.theta) / 6,
            w.phi + h * (k1.phi + 2 * k2.phi + 2 * k3.phi + k4.phi) / 6,
            w.thetad + h * (k1.thetad + 2 * k2.thetad + 2 * k3.thetad + k4.thetad) / 6,
            w.phid + h * (k1.phid + 2 * k2.phid + 2 * k3.phid + k4.phid) / 6};
  }
  static void wrap(Walker* w) {
    if (w->theta >= M_PI) w->theta -= 2 * M_PI;
    if (w->theta < -M_PI) w->theta += 2 * M_PI;
    if (w->phi >= M_PI) w->phi -= 2 * M_PI;
    if (w->phi < -M_PI) w->phi += 2 * M_PI;
  }
  // False-position search for the time (from `start`) at which the swing foot reaches the
  // ground; each trial re-integrates from the bracket start.
  Walker locate_strike(const Walker& start, double y0, double y1, double u, double dt,
                       double* t_hit) const {
    Walker lo = start;
    double t0 = 0, t1 = dt;
    Walker trial = start;
    double t_trial = 0;
    for (int it = 0; it < 10; ++it) {
      const double delta = (t1 - t0) * y0 / (y0 - y1);
      trial = rk4(lo, u, delta);
      t_trial = t0 + delta;
      const double y = swing_foot_y(trial);
      if (std::fabs(y) < 1e-11) break;
      if (y > 0) {
        lo = trial;
        t0 = t_trial;
        y0 = y;
      } else {
        t1 = t_trial;
        y1 = y;
      }
    }
    *t_hit = t_trial;
    return trial;
  }

  int64_t control_step_us_ = 200000;
  int steps_ = 20;
  double slope_ = 0.004;
};

void request_walker(ConfigurationRequest* config) {
  config->push_back(
      CRP::Double("control_step", "double.control_step", "Control step time", 0.2).min(0));
  config->push_back(
      CRP::Int("integration_steps", "Number of integration steps per control step", 20).min(1));
  config->push_back(
      CRP::Double("slope_angle", "double.slope_angle", "Inclination of the slope", 0.004));
}

void configure_walker(Configuration& config, CompassWalkerSim* sim, const std::string& path) {
  const double step = config.get<double>("control_step");
  if (!(step >= 1e-6)) throw ConfigError("control_step must be at least 1e-6", path);
  sim->set(step, config.get<int>("integration_steps"), config.get<double>("slope_angle"));
}

class CompassWalkerModel : public Model {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    request_walker(config);
  }
  void configure(Configuration& config) override { configure_walker(config, &sim_, path()); }

  double step(const Vector& state, const Vector& actuation, Vector* next) override {
    require_state_size(state, kStateSize, "compass walker", path());
    sim_.step(state, actuation[0], next, false, nullptr);
    return sim_.control_step();
  }

 private:
  CompassWalkerSim sim_;
};

GRL_REGISTER_TYPE(CompassWalkerModel, "model/compass_walker",
                  "Simplest walker model from Garcia et al.");

// The same walker with its state kept inside the model, an optional sub-step log and, with
// use_avg_velocity, the hip velocity averaged over the control step.
class CompassWalkerSandboxModel : public SandboxModel {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    request_walker(config);
    config->push_back(
        CRP::Obj("exporter", "exporter",
                 "Optional exporter for transition log (supports time, state, observation)")
            .optional());
    config->push_back(
        CRP::Int("use_avg_velocity",
                 "Velocity type (0 = instantaneous, 1 = average over the control step)", 0)
            .range(0, 1));
  }

  void configure(Configuration& config) override {
    configure_walker(config, &sim_, path());
    exporter_ = config.object<Exporter>("exporter");
    average_ = config.get<bool>("use_avg_velocity");
    if (exporter_) exporter_->init({"time", "state", "observation"});
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") opened_[0] = opened_[1] = false;
  }

  void start(int test, const Vector& hint, Vector* state) override {
    require_state_size(hint, kStateSize, "compass walker", path());
    state_ = hint;
    *state = state_;
    if (exporter_) {
      exporter_->open(test ? "test" : "learn", opened_[test ? 1 : 0]);
      opened_[test ? 1 : 0] = true;
      export_row(state_);
    }
  }

  double step(const Vector& actuation, Vector* next) override {
    if (exporter_) {
      sim_.step(state_, actuation[0], &next_, average_, [this](const Vector& s) { export_row(s); });
    } else {
      sim_.step(state_, actuation[0], &next_, average_, nullptr);
    }
    state_.swap(next_);
    *next = state_;
    return sim_.control_step();
  }

 private:
  void export_row(const Vector& s) {
    row_.resize(3);
    row_[0] = Vector::Constant(1, s[kTime]);
    row_[1] = s;
    row_[2].resize(4);
    row_[2] << s[kTheta], s[kPhi] - 2 * s[kTheta], s[kThetaD], s[kPhiD] - 2 * s[kThetaD];
    exporter_->write(row_);
  }

  CompassWalkerSim sim_;
  Exporter* exporter_ = nullptr;
  bool average_ = false, opened_[2] = {false, false};
  Vector state_, next_;
  std::vector<Vector> row_;
};

GRL_REGISTER_TYPE(CompassWalkerSandboxModel, "sandbox_model/compass_walker",
                  "Simplest walker model from Garcia et al. with a sequential evaluation");

// Common parts of the walking tasks.
class CompassWalkerTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("timeout", "Learning episode timeout", 100).min(0));
    config->push_back(
        CRP::Double("initial_state_variation", "Variation of initial state", 0.2).range(0, 1));
    config->push_back(
        CRP::Double("slope_angle", "double.slope_angle", "Inclination of the slope", 0.004));
    config->push_back(CRP::Double("negative_reward", "Negative reward on a fall (0 = none)", -100));
    config->push_back(CRP::Vec("observe", "State elements observed by an agent",
                               make_vector({1, 1, 1, 1, 1, 0, 0})));
    config->push_back(CRP::Int("steps", "number of steps after which task is terminated", 0));
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    timeout_ = config.get<double>("timeout");
    variation_ = config.get<double>("initial_state_variation");
    slope_ = config.get<double>("slope_angle");
    negative_reward_ = config.get<double>("negative_reward");
    steps_ = config.get<int>("steps");
    const Vector mask = config.get<Vector>("observe");
    if (mask.size() != 7) {
      throw ConfigError(
          "'observe' should have 7 elements (a 0/1 mask), found " + std::to_string(mask.size()),
          path());
    }
    observed_.clear();
    for (int i = 0; i < 7; ++i)
      if (mask[i] != 0) observed_.push_back(i);
    if (observed_.empty()) throw ConfigError("'observe' selects no element", path());
    const Vector full_min = make_vector({-M_PI / 8, -M_PI / 4, -M_PI, -M_PI, 0, 0, 0});
    const Vector full_max = make_vector({M_PI / 8, M_PI / 4, M_PI, M_PI, 0.5, 5.0, kInf});
    Vector omin(static_cast<Eigen::Index>(observed_.size())), omax(omin.size());
    for (size_t k = 0; k < observed_.size(); ++k) {
      omin[static_cast<Eigen::Index>(k)] = full_min[observed_[k]];
      omax[static_cast<Eigen::Index>(k)] = full_max[observed_[k]];
    }
    double rmin, rmax;
    action_range_ = reward_range(&rmin, &rmax);
    provide(config, omin, omax, make_vector({-action_range_}), make_vector({action_range_}), rmin,
            rmax);
  }

  void start(int test, Vector* state) override {
    const double v = test ? 0.0 : variation_;
    const double nominal[4] = {0.1534, -0.1561, 0.3068, -0.0073};  // theta, thetad, phi, phid
    double x[4];
    // Resample until the walker has the energy to pass over the top of its stance leg. Without
    // variation (test episodes) the nominal state is used as it is.
    for (int attempt = 0;; ++attempt) {
      for (int i = 0; i < 4; ++i)
        x[i] = v > 0 ? nominal[i] * (1 - v + 2 * v * rng().uniform()) : nominal[i];
      if (v == 0 || x[1] * x[1] / 2 + std::cos(x[0]) * std::cos(slope_) >= std::cos(slope_)) break;
      if (attempt > 100000) throw NumericError(path(), "no start state with enough energy to walk");
    }
    state->setZero(kStateSize);
    (*state)[kTheta] = x[0];
    (*state)[kThetaD] = x[1];
    (*state)[kPhi] = x[2];
    (*state)[kPhiD] = x[3];
    (*state)[kLastHipX] = -std::sin(x[0]);
    (*state)[kHipVelocity] = -x[1] * std::cos(x[0]);
    (*state)[kTimeoutElement] = test ? 2 * timeout_ : timeout_;
  }

  void observe(const Vector& s, Observation* obs, int* terminal) const override {
    require_state_size(s, kStateSize, "compass walker", path());
    double full[7] = {
        s[kTheta],         s[kPhi] - 2 * s[kTheta], s[kThetaD],      s[kPhiD] - 2 * s[kThetaD],
        s[kStanceChanged], s[kHipVelocity],         s[kStepDistance]};
    obs->v.resize(static_cast<Eigen::Index>(observed_.size()));
    for (size_t k = 0; k < observed_.size(); ++k)
      obs->v[static_cast<Eigen::Index>(k)] = full[observed_[k]];
    if (fallen(s)) {
      *terminal = kAbsorbing;
    } else if (s[kTime] > s[kTimeoutElement] || (steps_ > 0 && s[kStanceChanged] != 0)) {
      *terminal = kTimeout;
    } else {
      *terminal = kContinue;
    }
    obs->absorbing = *terminal == kAbsorbing;
  }

  static bool fallen(const Vector& s) {
    return std::fabs(s[kTheta]) > M_PI / 8 || std::fabs(s[kPhi] - 2 * s[kTheta]) > M_PI / 4;
  }

 protected:
  // Sets the reward range; returns the torque limit.
  virtual double reward_range(double* rmin, double* rmax) const = 0;

  double timeout_ = 100, variation_ = 0.2, slope_ = 0.004, negative_reward_ = -100,
         action_range_ = 1.2;
  int steps_ = 0;
  std::vector<int> observed_;
};

class CompassWalkerWalkTask : public CompassWalkerTask {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    CompassWalkerTask::request(role, config);
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    if (negative_reward_ != 0 && fallen(next)) {
      *reward = negative_reward_;
    } else if (next[kStanceChanged] != 0) {
      *reward = std::min(200 * std::sin(next[kTheta]), 30.0);
    } else {
      *reward = -1;
    }
  }

 protected:
  double reward_range(double* rmin, double* rmax) const override {
    *rmin = std::min(negative_reward_, -1.0);
    *rmax = 30;
    return 1.2;
  }
};

GRL_REGISTER_TYPE(CompassWalkerWalkTask, "task/compass_walker/walk", "Compass walker walking task");

// Track a reference hip velocity.
class CompassWalkerVrefTask : public CompassWalkerTask {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    CompassWalkerTask::request(role, config);
    config->push_back(CRP::Double("reference_velocity", "Reference velocity", 0.12));
    config->push_back(
        CRP::Int("per_step_reward", "If set, give reward per every step", 0).range(0, 1));
  }

  void configure(Configuration& config) override {
    vref_ = config.get<double>("reference_velocity");
    per_step_ = config.get<bool>("per_step_reward");
    CompassWalkerTask::configure(config);
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    if (negative_reward_ != 0 && fallen(next)) {
      *reward = negative_reward_;
      return;
    }
    *reward = tracking(next) - control_cost(a);
  }

 protected:
  double tracking(const Vector& next) const {
    if (per_step_ && next[kStanceChanged] == 0) return 0;
    const double e = next[kHipVelocity] - vref_;
    return 0.1 * std::max(0.0, 4 - 100 * e * e);
  }
  virtual double control_cost(const Vector& a) const { return 0; }
  double reward_range(double* rmin, double* rmax) const override {
    *rmin = std::min(negative_reward_, -control_cost(make_vector({10})));
    *rmax = 0.4;
    return 10;
  }

  double vref_ = 0.12;
  bool per_step_ = false;
};

GRL_REGISTER_TYPE(CompassWalkerVrefTask, "task/compass_walker/vref",
                  "Compass walker tracking velocity task");

// Velocity tracking with a quadratic torque cost (kTorqueCost * u^2).
class CompassWalkerVrefuTask : public CompassWalkerVrefTask {
 public:
  static constexpr double kTorqueCost = 0.001;
  static void request(const std::string& role, ConfigurationRequest* config) {
    CompassWalkerVrefTask::request(role, config);
  }

 protected:
  double control_cost(const Vector& a) const override { return kTorqueCost * a[0] * a[0]; }
};

GRL_REGISTER_TYPE(CompassWalkerVrefuTask, "task/compass_walker/vrefu",
                  "Compass walker tracking velocity task with controls minimization",
                  "task/compass_walker/lc", "task/compass_walker/lcu");

}  // namespace
}  // namespace grl
