// environment/ode: a rigid-body environment on the Open Dynamics Engine that reads everything
// about the task (world, observations, actions, reward, termination, timeout, start-state
// randomisation) from an XML scene file (ODE facts; the format is documented in docs/ode.md).
#include <cmath>
#include <filesystem>
#include <memory>

#include "grl/core/log.h"
#include "grl/environments/environment.h"
#include "scene.h"
#include "simulator.h"

#ifndef GRL_ODE_SCENE_DIR
#define GRL_ODE_SCENE_DIR "addons/ode/scenes"
#endif

namespace grl {
namespace {

namespace fs = std::filesystem;

class OdeEnvironment : public Environment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Str("xml", "XML configuration filename", "robot.xml"));
    config->push_back(CRP::Int("randomize", "Randomize initial state", 0).range(0, 1));
    config->push_back(CRP::Int("visualize", "Whether to display 3D visualization", 0).range(0, 1));
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    randomize_ = config.get<int>("randomize") != 0;
    if (config.get<int>("visualize"))
      log::info(path(), "visualize is accepted and ignored: environment/ode runs headless");
    const std::string file = find_scene(config.get<std::string>("xml"));
    scene_ = ode::load_scene(file);
    build_simulation();
    Vector omin(statevars_.size()), omax(statevars_.size());
    for (size_t i = 0; i < statevars_.size(); ++i) {
      omin[static_cast<Eigen::Index>(i)] = statevars_[i].min;
      omax[static_cast<Eigen::Index>(i)] = statevars_[i].max;
    }
    Vector amin(actionvars_.size()), amax(actionvars_.size());
    for (size_t i = 0; i < actionvars_.size(); ++i) {
      amin[static_cast<Eigen::Index>(i)] = actionvars_[i].min;
      amax[static_cast<Eigen::Index>(i)] = actionvars_[i].max;
    }
    config.set("observation_dims", static_cast<int64_t>(statevars_.size()));
    config.set("observation_min", omin);
    config.set("observation_max", omax);
    config.set("action_dims", static_cast<int64_t>(actionvars_.size()));
    config.set("action_min", amin);
    config.set("action_max", amax);
    config.set("reward_min", reward_min_);
    config.set("reward_max", reward_max_);
  }

  // A new run starts from a freshly built simulation, so that run 2 of an experiment equals
  // run 2 alone: the load-time initial condition (used by every episode without `randomize`)
  // is drawn again from the re-seeded random stream, and nothing the previous run left in the
  // ODE world can matter. (Within a run, episodes with the same start already start from the
  // same world: tests/addons/ode_environment_test.cpp, OdeEpisodes.)
  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") build_simulation();
  }

  void start(int test, Observation* obs) override {
    try {
      sim_->reset(randomize_);
      sim_->control_step();
      sim_->check_finite(path());
    } catch (const NumericError&) {
      throw;
    } catch (const Error& e) {
      throw NumericError(path(), e.what());
    }
    observe(obs);
    // Evaluated once so that "previous value" (name~) sensors are defined in the first step.
    if (!reward_.empty()) reward_.eval();
    if (!termination_.empty()) termination_.eval();
    steps_ = 0;
  }

  double step(const Vector& action, Observation* obs, double* reward, int* terminal) override {
    if (action.size() != static_cast<Eigen::Index>(actionvars_.size()) && !warned_size_) {
      log::warning(path(), "expected " + std::to_string(actionvars_.size()) +
                               " action entries, found " + std::to_string(action.size()));
      warned_size_ = true;
    }
    try {
      for (size_t i = 0; i < actionvars_.size(); ++i) {
        const Eigen::Index k = static_cast<Eigen::Index>(i);
        const double value = actionvars_[i].expression.eval(k < action.size() ? action[k] : 0);
        for (ode::Actuator* a : actionvars_[i].actuators) sim_->command(a, value);
      }
      sim_->control_step();
      sim_->check_finite(path());
    } catch (const NumericError&) {
      throw;
    } catch (const Error& e) {
      throw NumericError(path(), e.what());
    }
    ++steps_;
    observe(obs);
    *reward = reward_.empty() ? 0.0 : reward_.eval();
    const bool absorbing = !termination_.empty() && termination_.eval() != 0;
    // Elapsed time in whole microseconds, compared strictly (facts 2). Computed from the step
    // count, so it does not depend on how long the simulator clock has been running.
    const double elapsed_us = std::trunc(static_cast<double>(steps_) * sim_->step_time() * 1e6);
    if (absorbing) {
      *terminal = kAbsorbing;
    } else if (timeout_ > 0 && elapsed_us > timeout_ * 1e6) {
      *terminal = kTimeout;
    } else {
      *terminal = kContinue;
    }
    obs->absorbing = absorbing;
    return sim_->step_time();
  }

 private:
  struct StateVar {
    ode::Expression expression;
    double min = 0, max = 0;
  };
  struct ActionVar {
    ode::Expression expression;
    std::vector<ode::Actuator*> actuators;
    double min = 0, max = 0;
  };

  std::string find_scene(const std::string& name) const {
    std::vector<fs::path> candidates = {fs::path(name), fs::path(GRL_ODE_SCENE_DIR) / name,
                                        fs::path(GRL_ODE_SCENE_DIR) / fs::path(name).filename()};
    for (const fs::path& p : candidates)
      if (!name.empty() && fs::is_regular_file(p)) return p.string();
    throw ConfigError("scene file '" + name + "' not found (looked in the working directory and " +
                          GRL_ODE_SCENE_DIR + ")",
                      path());
  }

  void build_simulation() {
    const ode::XmlNode& ode_section = scene_.section("ode");
    // The expressions point into the simulation they were compiled against.
    statevars_.clear();
    actionvars_.clear();
    reward_ = ode::Expression();
    termination_ = ode::Expression();
    sim_.reset();
    try {
      sim_ = std::make_unique<ode::Simulator>(ode_section, &rng());
    } catch (const ConfigError&) {
      throw;
    } catch (const Error& e) {
      throw ConfigError(e.what(), path(), ode_section.location());
    }
    read_policy(scene_.section("policy"));
  }

  void read_policy(const ode::XmlNode& policy) {
    timeout_ = policy.number("trialTimeoutSeconds", 20);
    for (const ode::XmlNode* s : policy.all("statevar")) {
      StateVar v;
      v.expression.compile(s->str("expression"), sim_.get(), false, *s);
      v.min = s->number("min");
      v.max = s->number("max");
      statevars_.push_back(std::move(v));
    }
    for (const ode::XmlNode* a : policy.all("actionvar")) {
      ActionVar v;
      v.expression.compile(a->str("expression"), sim_.get(), true, *a);
      v.min = a->number("min");
      v.max = a->number("max");
      const auto variables = a->all("variable");
      if (variables.empty()) throw a->error("expected at least one <variable>, found none");
      for (const ode::XmlNode* var : variables)
        v.actuators.push_back(sim_->actuator(var->text, *var));
      actionvars_.push_back(std::move(v));
    }
    if (const ode::XmlNode* t = policy.child("termination"))
      termination_.compile(t->str("expression"), sim_.get(), false, *t);
    if (const ode::XmlNode* r = policy.child("reward")) {
      reward_.compile(r->str("expression"), sim_.get(), false, *r);
      reward_min_ = r->number("min");
      reward_max_ = r->number("max");
    }
  }

  void observe(Observation* obs) {
    obs->v.resize(static_cast<Eigen::Index>(statevars_.size()));
    for (size_t i = 0; i < statevars_.size(); ++i)
      obs->v[static_cast<Eigen::Index>(i)] = statevars_[i].expression.eval();
    obs->absorbing = false;
  }

  ode::XmlNode scene_;
  std::unique_ptr<ode::Simulator> sim_;
  std::vector<StateVar> statevars_;
  std::vector<ActionVar> actionvars_;
  ode::Expression reward_, termination_;
  double reward_min_ = 0, reward_max_ = 0, timeout_ = 20;
  int64_t steps_ = 0;
  bool randomize_ = false, warned_size_ = false;
};

GRL_REGISTER_TYPE(OdeEnvironment, "environment/ode", "Open Dynamics Engine simulation environment");

}  // namespace
}  // namespace grl
