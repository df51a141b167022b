// Mountain world (environment facts, section 5): dynamics/mountain and task/mountain/regulator.
// A car on a procedurally generated 2-D terrain (mapping/puddle), not the 1-D mountain car.
#include <cmath>

#include "grl/core/component.h"
#include "grl/environments/environment.h"
#include "grl/environments/puddle_map.h"
#include "grl/environments/regulator.h"

namespace grl {
namespace {

// State [x, y, xd, yd, t]; actuation [ux, uy].
class MountainDynamics : public Dynamics {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("mass", "Car mass", 1).min(0));
    config->push_back(CRP::Double("gravity", "Gravitational acceleration", 1).min(0));
    config->push_back(
        CRP::Double("friction", "Coefficient of viscous friction between car and ground", 0.05)
            .min(0));
    config->push_back(CRP::Double("stiffness", "Spring constant of walls", 1000).min(0));
    config->push_back(CRP::Obj("map", "mapping/puddle", "Height map"));
  }

  void configure(Configuration& config) override {
    mass_ = config.get<double>("mass");
    if (!(mass_ > 0)) throw ConfigError("mass must be positive", path());
    gravity_ = config.get<double>("gravity");
    friction_ = config.get<double>("friction");
    stiffness_ = config.get<double>("stiffness");
    map_ = &config.require<PuddleMap>("map");
  }

  void eval(const Vector& s, const Vector& u, Vector* xd) const override {
    const double x = s[0], y = s[1];
    const double ax = std::atan2(map_->height(x + 0.01, y) - map_->height(x - 0.01, y), 0.02);
    const double ay = std::atan2(map_->height(x, y + 0.01) - map_->height(x, y - 0.01), 0.02);
    double xacc = (u[0] / mass_ - gravity_ * (friction_ * s[2] + std::sin(ax))) * std::cos(ax);
    double yacc = (u[1] / mass_ - gravity_ * (friction_ * s[3] + std::sin(ay))) * std::cos(ay);
    if (x < 0) xacc -= stiffness_ * x;
    if (x > 1) xacc -= stiffness_ * (x - 1);
    if (y < 0) yacc -= stiffness_ * y;
    if (y > 1) yacc -= stiffness_ * (y - 1);
    (*xd)[0] = s[2];
    (*xd)[1] = s[3];
    (*xd)[2] = xacc;
    (*xd)[3] = yacc;
    (*xd)[4] = 1;
  }

 private:
  double mass_ = 1, gravity_ = 1, friction_ = 0.05, stiffness_ = 1000;
  const PuddleMap* map_ = nullptr;
};

GRL_REGISTER_TYPE(MountainDynamics, "dynamics/mountain", "Mountain world dynamics");

class MountainRegulatorTask : public RegulatorTask {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    RegulatorTask::request(role, config);
    request_defaults(config, make_vector({0.1, 0.1, 0, 0}), make_vector({0.9, 0.9, 0, 0}),
                     make_vector({0.1, 0.1, 0, 0}), make_vector({1, 1, 0, 0}),
                     make_vector({0.01, 0.01}), 20);
  }

  void configure(Configuration& config) override {
    RegulatorTask::configure(config);
    require_sizes(4, 2, "mountain");
    provide(config, make_vector({0, 0, -2, -2}), make_vector({1, 1, 2, 2}), make_vector({-1, -1}),
            make_vector({1, 1}), -1000, 0);
  }
};

GRL_REGISTER_TYPE(MountainRegulatorTask, "task/mountain/regulator",
                  "Mountain world regulator task");

}  // namespace
}  // namespace grl
