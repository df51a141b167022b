// Pinball (environment facts, section 8): model/pinball, task/pinball/movement and
// task/pinball/regulator. A ball on a plate with polygon obstacles, integrated with explicit
// Euler (position first) and reflected at obstacle edges.
#include <cmath>
#include <vector>

#include "grl/core/component.h"
#include "grl/environments/environment.h"
#include "grl/environments/regulator.h"

namespace grl {
namespace {

struct Point {
  double x, y;
};
using Polygon = std::vector<Point>;

// Vertex order fixes the edge normals (l_y, -l_x): the wall is listed clockwise so its normals
// point into the box, the blocks counter-clockwise so theirs point out of the blocks.
std::vector<Polygon> maze(int id) {
  const Polygon wall = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  if (id == 1) {
    return {wall,
            {{0.2, 0}, {0.3, 0}, {0.3, 0.7}, {0.5, 0.7}, {0.5, 0.8}, {0.2, 0.8}},
            {{0.5, 0.2}, {0.8, 0.2}, {0.8, 1.0}, {0.7, 1.0}, {0.7, 0.3}, {0.5, 0.3}}};
  }
  return {wall,
          {{0.2, 0}, {0.4, 0}, {0.4, 0.8}, {0.2, 0.8}},
          {{0.6, 0.2}, {0.8, 0.2}, {0.8, 1.0}, {0.6, 1.0}}};
}

// State [x, y, xd, yd, t]; action [ax, ay] (accelerations).
class PinballModel : public Model {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(
        CRP::Double("control_step", "double.control_step", "Control step time", 0.05).min(0));
    config->push_back(
        CRP::Int("integration_steps", "Number of integration steps per control step", 5).min(1));
    config->push_back(CRP::Double("restitution", "Coefficient of restitution", 0.5).range(0, 1));
    config->push_back(CRP::Double("radius", "Ball radius", 0.01).min(0));
    config->push_back(CRP::Int("maze", "Maze ID", 0).range(0, 1));
  }

  void configure(Configuration& config) override {
    control_step_ = config.get<double>("control_step");
    if (!(control_step_ > 0)) throw ConfigError("control_step must be positive", path());
    steps_ = config.get<int>("integration_steps");
    restitution_ = config.get<double>("restitution");
    radius_ = config.get<double>("radius");
    obstacles_ = maze(config.get<int>("maze"));
  }

  double step(const Vector& state, const Vector& a, Vector* next) override {
    require_state_size(state, 5, "pinball", path());
    // On local copies (kept in registers), with the same operations in the same order.
    const double ax = a[0], ay = a[1];
    double x = state[0], y = state[1], vx = state[2], vy = state[3];
    const double t = state[4];
    const double h = control_step_ / steps_;
    for (int i = 0; i < steps_; ++i) {
      x += vx * h;
      y += vy * h;
      vx += ax * h;
      vy += ay * h;
      for (const Polygon& p : obstacles_) collide(p, x, y, &vx, &vy);
    }
    if (next->size() != 5) next->resize(5);
    Vector& s = *next;
    s[0] = x;
    s[1] = y;
    s[2] = vx;
    s[3] = vy;
    s[4] = t + control_step_;
    return control_step_;
  }

 private:
  void collide(const Polygon& poly, double px, double py, double* vx_out, double* vy_out) const {
    // Edge k runs from vertex k - 1 (the last vertex for k = 0) to vertex k; the previous vertex
    // is carried along instead of computed with a modulo (an integer division per edge).
    const Point* prev = &poly.back();
    for (const Point& b : poly) {
      const Point& a = *prev;
      prev = &b;
      const double lx = b.x - a.x, ly = b.y - a.y;
      const double l2 = lx * lx + ly * ly;
      // Projection parameter as the reference computes it: the norm of the element-wise product
      // (equal to |dot| / |l|^2 for axis-aligned edges).
      const double ex = (px - a.x) * lx, ey = (py - a.y) * ly;
      const double t = std::sqrt(ex * ex + ey * ey) / l2;
      double dx, dy;
      if (t > 1) {
        dx = px - b.x;
        dy = py - b.y;
      } else {
        dx = px - (a.x + t * lx);
        dy = py - (a.y + t * ly);
      }
      if (std::sqrt(dx * dx + dy * dy) < radius_) {
        const double nx = ly, ny = -lx;
        double& vx = *vx_out;
        double& vy = *vy_out;
        if (nx * vx + ny * vy < 0) {
          const double phi = 2 * std::atan2(ny, nx) - std::atan2(vy, vx) + M_PI;
          const double speed = restitution_ * std::sqrt(vx * vx + vy * vy);
          vx = speed * std::cos(phi);
          vy = speed * std::sin(phi);
        }
      }
    }
  }

  double control_step_ = 0.05, restitution_ = 0.5, radius_ = 0.01;
  int steps_ = 5;
  std::vector<Polygon> obstacles_;
};

GRL_REGISTER_TYPE(PinballModel, "model/pinball", "Model of a ball on a plate");

const Vector& pinball_obs_min() {
  static const Vector v = make_vector({0, 0, -2, -2});
  return v;
}
const Vector& pinball_obs_max() {
  static const Vector v = make_vector({1, 1, 2, 2});
  return v;
}

class PinballMovementTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("tolerance", "Goal tolerance", 0.05).min(0));
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    tolerance_ = config.get<double>("tolerance");
    provide(config, pinball_obs_min(), pinball_obs_max(), make_vector({-1, -1}),
            make_vector({1, 1}), -1, 100);
  }

  void start(int test, Vector* state) override {
    state->resize(5);
    *state << 0.1, 0.1, 0, 0, 0;
  }

  void observe(const Vector& s, Observation* obs, int* terminal) const override {
    obs->v = s.head(4);
    *terminal = succeeded(s) ? kAbsorbing : (s[4] > kTimeout_ ? kTimeout : kContinue);
    obs->absorbing = *terminal == kAbsorbing;
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    *reward = succeeded(next) ? 100 : -1;
  }

  bool invert(const Observation& obs, Vector* state, double time) const override {
    state->resize(5);
    *state << obs.v.head(4), time;
    return true;
  }

  bool succeeded(const Vector& s) const {
    return std::fabs(s[0] - 0.9) < tolerance_ && std::fabs(s[1] - 0.9) < tolerance_;
  }
  static constexpr double kTimeout_ = 10;

 private:
  double tolerance_ = 0.05;
};

GRL_REGISTER_TYPE(PinballMovementTask, "task/pinball/movement", "Pinball movement task");

class PinballRegulatorTask : public RegulatorTask {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    RegulatorTask::request(role, config);
    request_defaults(config, make_vector({0.1, 0.1, 0, 0}), make_vector({0.9, 0.9, 0, 0}),
                     make_vector({0.01, 0.01, 0, 0}), make_vector({5, 1, 0, 0}),
                     make_vector({0.01, 0.01}), 20);
  }

  void configure(Configuration& config) override {
    RegulatorTask::configure(config);
    require_sizes(4, 2, "pinball");
    provide(config, pinball_obs_min(), pinball_obs_max(), make_vector({-1, -1}),
            make_vector({1, 1}), -1000, 0);
  }
};

GRL_REGISTER_TYPE(PinballRegulatorTask, "task/pinball/regulator", "Pinball regulator task");

}  // namespace
}  // namespace grl
