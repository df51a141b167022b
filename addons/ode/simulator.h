// The rigid-body world of an environment/ode scene (ODE facts, sections 4-8): bodies, joints,
// motors, geoms and contacts built from the scene's <ode> section, sensors and actuators looked
// up by name, and expressions (muParser) over sensor values.
#pragma once

#include <ode/ode.h>

#include <Eigen/Core>
#include <array>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "grl/core/rng.h"
#include "scene.h"

namespace mu {
class Parser;
}

namespace grl::ode {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

class Simulator;
struct Object;

// An expression that is evaluated at run time (statevar, reward, initial conditions): muParser
// syntax over sensor names, `name~` (the value at this expression's previous evaluation) and,
// where allowed, `x` (the action entry, or a uniform random number for initial conditions).
class Expression {
 public:
  Expression();
  ~Expression();
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;

  // Compiles `text`; unknown names are a ConfigError located at `where`.
  void compile(const std::string& text, Simulator* sim, bool uses_x, const XmlNode& where);
  // Evaluates on the current sensor snapshot with the given x.
  double eval(double x = 0);
  const std::string& text() const { return text_; }
  bool empty() const { return parser_ == nullptr; }

 private:
  struct Previous {
    const double* current = nullptr;
    double value = 0;
  };
  std::string text_;
  std::unique_ptr<mu::Parser> parser_;
  std::unique_ptr<double> x_;
  std::deque<Previous> previous_;
  bool evaluated_ = false;
};

// A rotation given as axis-angle or as two axes (facts 5.6), each component an expression.
struct RotationSpec {
  enum Kind { kIdentity, kAxisAngle, kTwoAxes } kind = kIdentity;
  std::array<Expression, 6> values;  // axis x,y,z + angle, or Xaxis x,y,z + Yaxis x,y,z

  Mat3 evaluate(Rng* rng, double* angle = nullptr);
};

struct Body {
  std::string name;
  Object* object = nullptr;
  dBodyID id = nullptr;
  Vec3 cm = Vec3::Zero();               // centre of mass in the body reference frame
  std::map<std::string, Vec3> anchors;  // body reference frame
  Mat3 rotation = Mat3::Identity();     // rotation used by the last assembly
  // The world position of a point given in the body reference frame.
  Vec3 world_point(const Vec3& p) const;
};

struct Motor {
  enum Type { kTorque, kForce, kServo } type = kTorque;
  int axis = 0;
  double damping = 0;
  // Servo (DC motor with gearbox), facts 5.3.
  double k = 0, resistance = 1, ratio = 1, efficiency = 1, supply = 0, armature = 0, tracker_k = 0,
         tracker_d = 0;
  double disc_angle = 0, disc_rate = 0;
  // Commands, held until the next step.
  double torque = 0, voltage = 0;
};

struct Joint {
  enum Type { kHinge, kSlider, kBall, kUniversal, kFixed } type = kHinge;
  std::string name;
  Object* object = nullptr;
  dJointID id = nullptr;
  Body *body1 = nullptr, *body2 = nullptr;  // nullptr = world
  std::string anchor1, anchor2;
  double dry_friction = 0;
  std::vector<Motor> motors;

  double position() const;  // hinge angle or slider position
  double rate() const;
  void add_effort(double effort) const;  // torque (hinge) or force (slider)
};

struct Geom {
  std::string name;
  Object* object = nullptr;
  dGeomID id = nullptr;
  int material = 0;
  bool contact = false;
  std::vector<double> heights;  // heightfield samples (kept alive for ODE)
  dHeightfieldDataID heightfield = nullptr;
};

struct InitialCondition {
  Body* body = nullptr;
  RotationSpec rotation;
};

struct ExternalForce {
  Body* body = nullptr;
  Vec3 force = Vec3::Zero(), point = Vec3::Zero();
};

struct FixedPoint {
  Body* body = nullptr;
  Vec3 point = Vec3::Zero();
  std::array<Expression, 3> world;
  Vec3 target = Vec3::Zero();  // the world position drawn at the last assembly
};

struct Object {
  std::string name;
  dSpaceID space = nullptr;
  std::vector<std::unique_ptr<Body>> bodies;
  std::vector<std::unique_ptr<Joint>> joints;
  std::vector<std::unique_ptr<Geom>> geoms;
  std::vector<InitialCondition> initial;
  std::vector<ExternalForce> forces;
  std::unique_ptr<FixedPoint> fixed;

  Body* body(const std::string& n) const;
  Joint* joint(const std::string& n) const;
  Geom* geom(const std::string& n) const;
};

// A command input, e.g. robot.hip.torque.
struct Actuator {
  enum Mode { kTorque, kForce, kVoltage, kAnchorForce } mode = kTorque;
  Motor* motor = nullptr;
  const Joint* joint = nullptr;
  Body* body = nullptr;
  Vec3 point = Vec3::Zero(), direction = Vec3::Zero();
  double command = 0;
};

class Simulator {
 public:
  // Builds the world from the scene's <ode> section. Initial-condition draws use `rng`.
  Simulator(const XmlNode& ode, Rng* rng);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // A sensor value, refreshed by snapshot(); nullptr if `name` names no sensor.
  const double* sensor(const std::string& name);
  // The actuator called `name`; ConfigError at `where` if there is none.
  Actuator* actuator(const std::string& name, const XmlNode& where);

  // Re-assembles every object at its initial condition (re-drawn if `randomize`), zeroes
  // velocities and commands.
  void reset(bool randomize);
  // Sets an actuator command (applied from the next sub-step on).
  void command(Actuator* a, double value);
  void zero_commands();
  // One control step with the current commands (facts 8): the sensor snapshot is taken at the
  // end, or `delay` seconds before it.
  void control_step();
  // Throws NumericError if the world contains NaN or Inf.
  void check_finite(const std::string& path) const;

  double step_time() const { return step_time_; }
  double clock() const { return clock_; }
  const Object* object(const std::string& n) const;

 private:
  struct Sensor {
    std::function<double()> read;
    double value = 0;
  };

  void build_object(const XmlNode& node);
  void build_body(Object* o, const XmlNode& n);
  void build_geom(Object* o, const XmlNode& n);
  // Reads a joint's bodies and anchors (false for unsupported types, which are skipped).
  bool describe_joint(Object* o, const XmlNode& n);
  // Creates the ODE joint in the assembled pose (this fixes its zero position).
  void create_joint(Joint* j, const XmlNode& n);
  void build_collisions(const XmlNode& n);
  Body* lookup_body(Object* o, const XmlNode& anchor, Vec3* point) const;
  // Places the object at its initial condition; `redraw` re-evaluates the expressions,
  // `perturb` adds the Leo start perturbation (facts 6).
  void assemble(Object* o, bool redraw, bool perturb);
  void release();
  void substeps(int n, double h);
  void apply_actuation(double h);
  void collide();
  void snapshot();
  void kd(double k, double d, double* erp, double* cfm) const;
  std::function<double()> make_sensor(const std::string& name);

  static void near_callback(void* data, dGeomID a, dGeomID b);

  Rng* rng_;
  dWorldID world_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  std::vector<std::unique_ptr<Object>> objects_;
  std::map<std::string, Vec3> world_anchors_;
  std::vector<std::pair<dSpaceID, dSpaceID>> collide_pairs_;
  struct Surface {
    int m1, m2;
    dSurfaceParameters params;
  };
  std::vector<Surface> surfaces_;
  std::array<dContact, 10> contact_buffer_;
  std::map<std::string, std::unique_ptr<Sensor>> sensors_;
  std::vector<Sensor*> sensor_list_;
  std::deque<Actuator> actuators_;
  std::map<std::string, Actuator*> actuator_names_;
  double step_time_ = 0, h_ = 0, delay_ = 0, clock_ = 0;
  int substeps_ = 1, rest_steps_ = 0, delay_steps_ = 0;
  double rest_h_ = 0, delay_h_ = 0;
  double world_erp_ = 0.2, world_cfm_ = 0;
  bool moved_ = true;
};

}  // namespace grl::ode
