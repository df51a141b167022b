// Puddle world (environment facts, section 6): model/puddle and task/puddle/regulator. A point
// mass on the unit square whose velocity is damped in puddles (mapping/puddle gives the depth).
#include <cmath>

#include "grl/core/component.h"
#include "grl/environments/environment.h"
#include "grl/environments/puddle_map.h"
#include "grl/environments/regulator.h"

namespace grl {
namespace {

constexpr double kSubStep = 0.01;
constexpr int kSubSteps = 5;

// State [x, y, xd, yd, t]; action [ux, uy]. Its own Euler stepping: 5 sub-steps of 0.01 s.
class PuddleModel : public Model {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("drag", "Velocity multiplier for puddles", 1).range(0, 1));
    config->push_back(CRP::Obj("map", "mapping/puddle", "Puddle map"));
  }

  void configure(Configuration& config) override {
    drag_ = config.get<double>("drag");
    map_ = &config.require<PuddleMap>("map");
  }

  double step(const Vector& state, const Vector& u, Vector* next) override {
    require_state_size(state, 5, "puddle", path());
    const double depth = map_->height(state[0], state[1]);
    const double rho = std::pow(drag_ + (1 - drag_) * depth, 0.2);
    // On local copies (the compiler keeps them in registers; through the vectors it would have
    // to reload the action after every store), with the same operations in the same order.
    const double ux = u[0], uy = u[1];
    double s[5] = {state[0], state[1], state[2], state[3], state[4]};
    for (int i = 0; i < kSubSteps; ++i) {
      s[0] += kSubStep * s[2];
      s[1] += kSubStep * s[3];
      s[2] = (s[2] + kSubStep * ux) * rho;
      s[3] = (s[3] + kSubStep * uy) * rho;
      s[4] += kSubStep;
      for (int d = 0; d < 2; ++d) {
        if ((s[d] < 0 && s[d + 2] < 0) || (s[d] > 1 && s[d + 2] > 0)) s[d + 2] *= -0.5;
      }
    }
    if (next->size() != 5) next->resize(5);
    for (int i = 0; i < 5; ++i) (*next)[i] = s[i];
    return kSubStep * kSubSteps;
  }

 private:
  double drag_ = 1;
  const PuddleMap* map_ = nullptr;
};

GRL_REGISTER_TYPE(PuddleModel, "model/puddle", "Puddle world model");

class PuddleRegulatorTask : public RegulatorTask {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    RegulatorTask::request(role, config);
    request_defaults(config, make_vector({0.1, 0.1, 0, 0}), make_vector({0.9, 0.9, 0, 0}),
                     make_vector({0.1, 0.1, 0, 0}), make_vector({1, 1, 0, 0}),
                     make_vector({0.01, 0.01}), 20);
    config->push_back(CRP::Double("penalty", "Penalty multiplier for puddles", 1).min(0));
    config->push_back(CRP::Obj("map", "mapping/puddle", "Puddle map"));
  }

  void configure(Configuration& config) override {
    RegulatorTask::configure(config);
    require_sizes(4, 2, "puddle");
    penalty_ = config.get<double>("penalty");
    map_ = &config.require<PuddleMap>("map");
    provide(config, make_vector({0, 0, -2, -2}), make_vector({1, 1, 2, 2}), make_vector({-1, -1}),
            make_vector({1, 1}), -1000, 0);
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    *reward = regulator_reward(s, a) - penalty_ * map_->height(s[0], s[1]);
  }

 private:
  double penalty_ = 1;
  const PuddleMap* map_ = nullptr;
};

GRL_REGISTER_TYPE(PuddleRegulatorTask, "task/puddle/regulator", "Puddle world regulator task");

}  // namespace
}  // namespace grl
