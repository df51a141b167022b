// environment/ode (addons/ode): the shipped pendulum and cart-pole scenes against the equations
// of dynamics/pendulum and dynamics/cart_pole, the scene file format, motors, contacts, sensors,
// randomisation and error reporting. Skipped when the add-on is not built.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "grl/core/configurable.h"
#include "grl/core/rng.h"
#include "grl/environments/environment.h"
#include "support/alloc_counter.h"
#include "support/test_util.h"

namespace grl {
namespace {

#define SKIP_WITHOUT_ODE()                                                \
  do {                                                                    \
    if (Registry::instance().find("environment/ode") == nullptr)          \
      GTEST_SKIP() << "the ode add-on is not built (install libode-dev)"; \
  } while (0)

std::string scene(const std::string& name) {
  return testing::source_path("addons/ode/scenes/" + name);
}

std::unique_ptr<ConfigTree> build_ode(const std::string& xml, int randomize = 0,
                                      uint64_t seed = 0) {
  return testing::build("environment:\n  type: environment/ode\n  xml: " + xml +
                            "\n  randomize: " + std::to_string(randomize) + "\n",
                        seed);
}

std::string ode_error(const std::string& xml) {
  return testing::build_error("environment:\n  type: environment/ode\n  xml: " + xml + "\n");
}

// Writes a scene file into `dir` and returns its path.
std::string write_scene(const std::string& dir, const std::string& name, const std::string& xml) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << xml;
  return path;
}

// A scene that takes a shipped scene's world and policy with its own constants first (which
// therefore win over the included file's, e.g. the number of sub-steps).
std::string override_scene(const std::string& dir, const std::string& shipped,
                           const std::string& constants) {
  return write_scene(dir, "override.xml",
                     "<configuration><constants>" + constants + "</constants><include><filename>" +
                         scene(shipped) +
                         "</filename><path>ode</path><path>policy</path></include>"
                         "</configuration>");
}

double wrap(double a) {  // into (-pi, pi]
  a = std::fmod(a, 2 * M_PI);
  if (a > M_PI) a -= 2 * M_PI;
  if (a <= -M_PI) a += 2 * M_PI;
  return a;
}

Vector vec(std::initializer_list<double> xs) {
  Vector v(static_cast<Eigen::Index>(xs.size()));
  Eigen::Index i = 0;
  for (double x : xs) v[i++] = x;
  return v;
}

Vector provided(const ConfigTree& tree, const std::string& path) {
  const Value* v = tree.value(path);
  EXPECT_NE(v, nullptr) << path;
  if (!v) return Vector();
  if (const double* d = std::get_if<double>(v)) return Vector::Constant(1, *d);
  if (const int64_t* i = std::get_if<int64_t>(v)) return Vector::Constant(1, double(*i));
  return std::get<Vector>(*v);
}

// --- Pendulum -------------------------------------------------------------------------------

const char* kPendulumModeled = R"(
environment:
  type: environment/modeled
  model:
    type: model/dynamical
    control_step: 0.03
    integration_steps: 5
    dynamics:
      type: dynamics/pendulum
  task:
    type: task/pendulum/swingup
)";

struct PendulumComparison {
  double angle_1s = 0, angle = 0, rate = 0;  // largest differences (after 1 s, in the episode)
  int steps = 0;
};

// Drives dynamics/pendulum + task/pendulum/swingup (RK4) and an ODE pendulum scene with the same
// piecewise-constant random voltages (some beyond the 3 V limit, which both clip) for one
// episode. Also checks terminal codes and that the scene's reward is the swing-up reward of its
// own transition.
PendulumComparison compare_pendulum(const std::string& xml) {
  auto modeled = testing::build(kPendulumModeled);
  auto ode = build_ode(xml);
  Environment* a = modeled->get<Environment>("environment");
  Environment* b = ode->get<Environment>("environment");
  Observation oa, ob;
  a->start(0, &oa);
  b->start(0, &ob);
  EXPECT_NEAR(oa[0], ob[0], 1e-12);
  EXPECT_NEAR(oa[1], ob[1], 1e-12);
  Rng rng(7);
  double u = 0;
  int ta = 0, tb = 0;
  PendulumComparison c;
  while (ta == 0 && c.steps < 1000) {
    if (c.steps % 10 == 0) u = rng.uniform(-4, 4);
    const Vector action = Vector::Constant(1, u);
    double ra, rb;
    a->step(action, &oa, &ra, &ta);
    b->step(action, &ob, &rb, &tb);
    ++c.steps;
    c.angle = std::max(c.angle, std::abs(wrap(oa[0] - ob[0])));
    c.rate = std::max(c.rate, std::abs(oa[1] - ob[1]));
    if (c.steps <= 33) c.angle_1s = c.angle;
    EXPECT_EQ(ta, tb) << "step " << c.steps;
    EXPECT_GE(ob[0], 0);
    EXPECT_LT(ob[0], 2 * M_PI);
    const double alpha = wrap(ob[0] - M_PI);  // distance from upright (phi = pi)
    EXPECT_NEAR(rb, -5 * alpha * alpha - 0.1 * ob[1] * ob[1] - u * u, 1e-9) << c.steps;
  }
  return c;
}

// Tolerance: the scene integrates with ODE's first-order (semi-implicit Euler) step of
// 0.03/120 s; over a 3 s swing-up episode with random voltages the largest differences from
// RK4 are about 0.008 rad and 0.06 rad/s.
TEST(OdeEnvironment, PendulumSceneMatchesDynamicsPendulum) {
  SKIP_WITHOUT_ODE();
  const PendulumComparison c = compare_pendulum("pendulum.xml");
  EXPECT_EQ(c.steps, 100);  // timeout 2.99 s, 0.03 s steps, as task/pendulum/swingup
  EXPECT_LT(c.angle, 0.02);
  EXPECT_LT(c.rate, 0.15);
}

// The differences are integration error: halving the ODE step halves them (first order).
TEST(OdeEnvironment, PendulumSceneErrorShrinksWithTheStep) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_pendulum_convergence");
  const PendulumComparison coarse =
      compare_pendulum(override_scene(dir, "pendulum.xml", "<substeps>30</substeps>"));
  const PendulumComparison fine =
      compare_pendulum(override_scene(dir, "pendulum.xml", "<substeps>60</substeps>"));
  const double ratio = coarse.angle_1s / fine.angle_1s;
  EXPECT_GT(ratio, 1.5);
  EXPECT_LT(ratio, 2.6);
}

TEST(OdeEnvironment, PendulumSceneProvidesTheSwingupRanges) {
  SKIP_WITHOUT_ODE();
  auto modeled = testing::build(kPendulumModeled);
  auto ode = build_ode("pendulum.xml");
  for (const char* name : {"observation_min", "observation_max", "action_min", "action_max",
                           "reward_min", "reward_max"}) {
    const Vector want = provided(*modeled, std::string("environment/task/") + name);
    const Vector got = provided(*ode, std::string("environment/") + name);
    ASSERT_EQ(want.size(), got.size()) << name;
    for (Eigen::Index i = 0; i < want.size(); ++i) EXPECT_NEAR(want[i], got[i], 1e-9) << name;
  }
  EXPECT_EQ(provided(*ode, "environment/observation_dims")[0], 2);
  EXPECT_EQ(provided(*ode, "environment/action_dims")[0], 1);
}

// --- Cart-pole ------------------------------------------------------------------------------

// dynamics/cart_pole's equations (environment facts, section 2), integrated independently with
// RK4. State [x, theta, xdot, omega], theta = 0 upright; no end stop (not reached here).
Vector cart_pole_derivative(const Vector& s, double f) {
  const double g = 9.8, mc = 1.0, mp = 0.1, l = 0.5, M = mc + mp;
  const double th = s[1], w = s[3];
  const double temp = (f + mp * l * w * w * std::sin(th)) / M;
  const double thacc = (g * std::sin(th) - std::cos(th) * temp) /
                       (l * (4.0 / 3.0 - mp * std::cos(th) * std::cos(th) / M));
  const double xacc = temp - mp * l * thacc * std::cos(th) / M;
  return vec({s[2], w, xacc, thacc});
}

Vector cart_pole_step(Vector s, double f, double dt, int n) {
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const Vector k1 = h * cart_pole_derivative(s, f);
    const Vector k2 = h * cart_pole_derivative(s + k1 / 2, f);
    const Vector k3 = h * cart_pole_derivative(s + k2 / 2, f);
    const Vector k4 = h * cart_pole_derivative(s + k3, f);
    s += (k1 + 2 * k2 + 2 * k3 + k4) / 6;
  }
  return s;
}

// Tolerance: ODE step 0.05/50 s (first order); over 4 s of random pushes the largest
// differences are about 1.5 mm, 0.004 rad, 1e-4 m/s and 0.002 rad/s.
TEST(OdeEnvironment, CartPoleSceneMatchesCartPoleEquations) {
  SKIP_WITHOUT_ODE();
  auto ode = build_ode("cart_pole.xml");
  Environment* env = ode->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  Vector s = vec({0, M_PI, 0, 0});
  EXPECT_NEAR(obs[0], 0, 1e-12);
  EXPECT_NEAR(obs[1], 0, 1e-12);  // phi = 0: hanging down
  Rng rng(3);
  double f = 0, dx = 0, dphi = 0, dxd = 0, dw = 0;
  for (int step = 1; step <= 80; ++step) {                              // 4 s
    if (step % 5 == 1) f = rng.uniform(-10, 10) - 8 * s[0] - 4 * s[2];  // stays near the middle
    double reward;
    int terminal;
    env->step(Vector::Constant(1, f), &obs, &reward, &terminal);
    s = cart_pole_step(s, f, 0.05, 50);
    ASSERT_EQ(terminal, 0);
    ASSERT_LT(std::abs(s[0]), 2.4);
    dx = std::max(dx, std::abs(obs[0] - s[0]));
    dphi = std::max(dphi, std::abs(wrap(obs[1] - (s[1] + M_PI))));
    dxd = std::max(dxd, std::abs(obs[2] - s[2]));
    dw = std::max(dw, std::abs(obs[3] - s[3]));
    // task/cart_pole/swingup's reward on the next state (no shaping, no action penalty).
    const double alpha = wrap(obs[1] - M_PI);
    EXPECT_NEAR(
        reward,
        -2 * obs[0] * obs[0] - 0.1 * obs[2] * obs[2] - alpha * alpha - 0.1 * obs[3] * obs[3], 1e-9);
  }
  EXPECT_LT(dx, 0.005);
  EXPECT_LT(dphi, 0.01);
  EXPECT_LT(dxd, 0.001);
  EXPECT_LT(dw, 0.01);
}

// A constant 0.5 N push from rest hanging down: the episode ends (absorbing, -10000) at the
// control step where the equations, integrated independently here, first give |x| > 2.4
// (65 steps; the facts quote 66 for dynamics/cart_pole reaching its end stop, a count whose
// convention they do not spell out, so the test relies on its own integration).
TEST(OdeEnvironment, CartPoleConstantPushEndsAbsorbingAtTheRailEnd) {
  SKIP_WITHOUT_ODE();
  Vector s = vec({0, M_PI, 0, 0});
  int expected = 0;
  while (std::abs(s[0]) <= 2.4) {
    s = cart_pole_step(s, 0.5, 0.05, 5);
    ++expected;
  }
  EXPECT_GT(expected, 60);
  EXPECT_LT(expected, 70);
  auto ode = build_ode("cart_pole.xml");
  Environment* env = ode->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  int steps = 0, terminal = 0;
  double reward = 0;
  while (terminal == 0 && steps < 500) {
    env->step(Vector::Constant(1, 0.5), &obs, &reward, &terminal);
    ++steps;
  }
  EXPECT_EQ(terminal, kAbsorbing);
  EXPECT_TRUE(obs.absorbing);
  EXPECT_EQ(steps, expected);
  EXPECT_LT(reward, -10000);
}

TEST(OdeEnvironment, CartPoleEpisodeTimesOutAfter200Steps) {
  SKIP_WITHOUT_ODE();
  auto ode = build_ode("cart_pole.xml");
  Environment* env = ode->get<Environment>("environment");
  Observation obs;
  for (int episode = 0; episode < 2; ++episode) {
    env->start(0, &obs);
    int steps = 0, terminal = 0;
    double reward;
    Rng rng(episode);
    while (terminal == 0) {
      env->step(Vector::Constant(1, rng.uniform(-5, 5) - 8 * obs[0] - 4 * obs[2]), &obs, &reward,
                &terminal);
      ++steps;
    }
    EXPECT_EQ(terminal, kTimeout);
    EXPECT_FALSE(obs.absorbing);
    EXPECT_EQ(steps, 200);  // 9.99 s timeout, 0.05 s steps
  }
}

// --- Scene file format ------------------------------------------------------------------------

// A one-body scene: a pole hanging from a world hinge, with `policy` as the policy section.
std::string hanging_pole(const std::string& constants, const std::string& policy,
                         const std::string& extra_object = "", const std::string& ode_extra = "") {
  return R"(<?xml version="1.0"?>
<configuration>
  <version>1.1</version>
  <constants>)" +
         constants + R"(</constants>
  <ode>
    <steptime>0.01</steptime>
    <subsamplingfactor>10</subsamplingfactor>
    <gravityZ>-9.81</gravityZ>
    <anchor><name>pivot</name><x>0</x><y>0</y><z>1</z></anchor>
    <object>
      <name>robot</name>
      <body>
        <name>pole</name>
        <mass>0.5</mass>
        <IXX>0.01</IXX><IYY>0.01</IYY><IZZ>0.01</IZZ>
        <anchor><name>top</name><x>0</x><y>0</y><z>0.25</z></anchor>
      </body>
      <initialcondition>
        <bodyname>pole</bodyname>
        <rotation><axis><x>0</x><y>1</y><z>0</z></axis><angle>0</angle></rotation>
      </initialcondition>
      <joint>
        <name>hinge</name><type>hinge</type>
        <anchor1><bodyname>pole</bodyname><anchorname>top</anchorname></anchor1>
        <anchor2><bodyname>world</bodyname><anchorname>pivot</anchorname></anchor2>
        <axisX>0</axisX><axisY>1</axisY><axisZ>0</axisZ>
        <motor><type>torque</type></motor>
      </joint>)" +
         extra_object + R"(
    </object>)" +
         ode_extra + R"(
  </ode>
  <policy>)" +
         policy + R"(
    <actionvar><variable>robot.hinge.torque</variable><expression>x</expression>
      <min>-1</min><max>1</max></actionvar>
  </policy>
</configuration>
)";
}

std::string statevar(const std::string& expr, const std::string& min = "0",
                     const std::string& max = "1") {
  return "<statevar><expression>" + expr + "</expression><min>" + min + "</min><max>" + max +
         "</max></statevar>";
}

TEST(OdeSceneFormat, ConstantsAreExpressionsInDocumentOrderAndTheFirstDefinitionWins) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_constants");
  // The included file defines a = 5 (ignored: the including file's a = 2 comes first) and
  // c = a + 1, evaluated after the including file's constants, so c = 3.
  write_scene(
      dir, "inner.xml",
      hanging_pole("<a>5</a><c>a + 1</c><dd>c*10</dd>",
                   statevar("robot.pole.z", "b", "c") + statevar("robot.pole.x", "-dd", "dd")));
  const std::string outer = write_scene(dir, "outer.xml", R"(<configuration>
  <constants><a>2</a><b>a*3 - 0.5</b></constants>
  <include><filename>inner.xml</filename><path>ode</path><path>policy</path></include>
</configuration>)");
  auto tree = build_ode(outer);
  EXPECT_NEAR(provided(*tree, "environment/observation_min")[0], 5.5, 1e-12);
  EXPECT_NEAR(provided(*tree, "environment/observation_max")[0], 3, 1e-12);
  EXPECT_NEAR(provided(*tree, "environment/observation_max")[1], 30, 1e-12);
  EXPECT_NEAR(provided(*tree, "environment/observation_min")[1], -30, 1e-12);
}

TEST(OdeSceneFormat, StringConstantsAreSubstitutedIntoRunTimeExpressions) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_strings");
  // `height` is a string constant (it names a sensor); `limit` is numeric.
  const std::string file = write_scene(
      dir, "s.xml",
      hanging_pole(
          "<limit>0.7</limit><height>robot.pole.z</height><low>(height &lt; limit)</low>",
          statevar("height") + "<termination><expression>low</expression></termination>" +
              "<reward><expression>10*height</expression><min>0</min><max>10</max></reward>"));
  auto tree = build_ode(file);
  Environment* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  // The pole's centre of mass hangs 0.25 m below the pivot at z = 1.
  EXPECT_NEAR(obs[0], 0.75, 1e-6);
  double reward;
  int terminal;
  env->step(Vector::Zero(1), &obs, &reward, &terminal);
  EXPECT_NEAR(reward, 10 * obs[0], 1e-12);
  EXPECT_EQ(terminal, 0);
  // Pushing the pole up (+1 N m) does not lower it; a limit above 0.75 terminates at once.
  const std::string file2 = write_scene(
      dir, "s2.xml",
      hanging_pole("<limit>0.8</limit><height>robot.pole.z</height><low>(height &lt; limit)</low>",
                   statevar("height") + "<termination><expression>low</expression></termination>"));
  auto tree2 = build_ode(file2);
  Environment* env2 = tree2->get<Environment>("environment");
  env2->start(0, &obs);
  env2->step(Vector::Zero(1), &obs, &reward, &terminal);
  EXPECT_EQ(terminal, kAbsorbing);
}

TEST(OdeSceneFormat, StringsSectionProtectsLiterals) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_literals");
  // A numeric constant called `pole` would rename the body to "3"...
  const std::string plain =
      write_scene(dir, "plain.xml", hanging_pole("<pole>3</pole>", statevar("robot.pole.z")));
  EXPECT_NE(ode_error(plain).find("unknown name 'robot.pole.z'"), std::string::npos)
      << ode_error(plain);
  // ...unless the strings section marks "pole" as a literal.
  std::string text = hanging_pole("<pole>3</pole>", statevar("robot.pole.z"));
  text.replace(text.find("<constants>"), 0, "<strings><s>pole</s></strings>");
  const std::string guarded = write_scene(dir, "guarded.xml", text);
  EXPECT_EQ(ode_error(guarded), "");
}

TEST(OdeSceneFormat, UnknownSensorIsAConfigErrorWithFileAndLine) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_unknown_sensor");
  const std::string file =
      write_scene(dir, "bad.xml", hanging_pole("", statevar("robot.hinge.angel")));
  const std::string e = ode_error(file);
  EXPECT_NE(e.find("bad.xml:"), std::string::npos) << e;
  EXPECT_NE(e.find("robot.hinge.angel"), std::string::npos) << e;
  // The statevar is on line 31 of the generated file.
  int line = 0;
  {
    std::ifstream in(file);
    std::string l;
    for (int n = 1; std::getline(in, l); ++n)
      if (l.find("angel") != std::string::npos) line = n;
  }
  EXPECT_NE(e.find("bad.xml:" + std::to_string(line)), std::string::npos) << e;
}

TEST(OdeSceneFormat, MissingOrMalformedInputIsAConfigError) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_malformed");
  std::string text = hanging_pole("", statevar("robot.pole.z"));
  std::string no_mass = text;
  no_mass.replace(no_mass.find("<mass>0.5</mass>"), 16, "");
  EXPECT_NE(ode_error(write_scene(dir, "nomass.xml", no_mass)).find("expected a <mass>"),
            std::string::npos);
  std::string bad_number = text;
  bad_number.replace(bad_number.find("<mass>0.5</mass>"), 16, "<mass>heavy</mass>");
  EXPECT_NE(ode_error(write_scene(dir, "badnum.xml", bad_number)).find("expected a number"),
            std::string::npos);
  std::string old = text;
  old.replace(old.find("<version>1.1</version>"), 22, "<version>1.0</version>");
  EXPECT_NE(ode_error(write_scene(dir, "old.xml", old)).find("older"), std::string::npos);
  EXPECT_NE(ode_error(write_scene(dir, "broken.xml", "<configuration><ode>")).find("cannot read"),
            std::string::npos);
  EXPECT_NE(ode_error(dir + "/missing.xml").find("not found"), std::string::npos);
  const std::string bad_include = write_scene(
      dir, "inc.xml",
      "<configuration><include><filename>nomass.xml</filename><path>nothere/</path></include>"
      "</configuration>");
  EXPECT_NE(ode_error(bad_include).find("path 'nothere/' not found"), std::string::npos)
      << ode_error(bad_include);
  std::string bad_actuator = text;
  bad_actuator.replace(bad_actuator.find("robot.hinge.torque"), 18, "robot.hinge.speed");
  EXPECT_NE(ode_error(write_scene(dir, "act.xml", bad_actuator)).find("unknown mode 'speed'"),
            std::string::npos);
}

TEST(OdeSceneFormat, BundledScenesResolveByBareName) {
  SKIP_WITHOUT_ODE();
  EXPECT_EQ(ode_error("cart_pole.xml"), "");
  EXPECT_EQ(ode_error("../addons/odesim/cfg/robot.xml"), "");  // the reference's default path
  EXPECT_EQ(ode_error(scene("cart_pole.xml")), "");
}

// --- Motors, sensors, contacts ---------------------------------------------------------------

// A free body on a slider (no gravity) pushed by a constant force: ODE's semi-implicit Euler
// gives v_n = a n h and x_n = a h^2 n (n+1) / 2 exactly.
std::string sled(const std::string& delay = "0") {
  return R"(<configuration><ode>
  <steptime>0.1</steptime><subsamplingfactor>10</subsamplingfactor><actuationdelay>)" +
         delay +
         R"(</actuationdelay>
  <anchor><name>o</name></anchor>
  <object><name>robot</name>
    <body><name>sled</name><mass>2</mass><IXX>1</IXX><IYY>1</IYY><IZZ>1</IZZ>
      <anchor><name>c</name></anchor></body>
    <joint><name>rail</name><type>slider</type>
      <anchor1><bodyname>sled</bodyname><anchorname>c</anchorname></anchor1>
      <anchor2><bodyname>world</bodyname><anchorname>o</anchorname></anchor2>
      <axisX>1</axisX><axisY>0</axisY><axisZ>0</axisZ>
      <motor><type>force</type></motor></joint>
  </object></ode>
  <policy>
    <statevar><expression>robot.rail.position</expression><min>-1</min><max>1</max></statevar>
    <statevar><expression>robot.rail.positionrate</expression><min>-1</min><max>1</max></statevar>
    <statevar><expression>robot.sled.velocity.x</expression><min>-1</min><max>1</max></statevar>
    <statevar><expression>robot.rail.torque</expression><min>-1</min><max>1</max></statevar>
    <actionvar><variable>robot.rail.force</variable><expression>2*x</expression>
      <min>-1</min><max>1</max></actionvar>
    <reward><expression>robot.rail.position - robot.rail.position~</expression>
      <min>-1</min><max>1</max></reward>
  </policy></configuration>)";
}

TEST(OdeMotors, ForceMotorOnASliderFollowsTheSemiImplicitEulerStep) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_sled");
  auto tree = build_ode(write_scene(dir, "sled.xml", sled()));
  Environment* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  EXPECT_NEAR(obs[0], 0, 1e-12);
  const double a = 2 * 1.5 / 2, h = 0.01;  // force = 2 * action (actionvar expression), mass 2
  double prev_x = 0;
  for (int step = 1; step <= 3; ++step) {
    double reward;
    int terminal;
    env->step(Vector::Constant(1, 1.5), &obs, &reward, &terminal);
    const int n = 10 * step;
    EXPECT_NEAR(obs[0], a * h * h * n * (n + 1) / 2, 1e-12);
    EXPECT_NEAR(obs[1], a * h * n, 1e-12);
    EXPECT_NEAR(obs[2], a * h * n, 1e-12);
    EXPECT_NEAR(obs[3], 3.0, 1e-12);              // the motor's command
    EXPECT_NEAR(reward, obs[0] - prev_x, 1e-12);  // position~ is the previous evaluation's
    EXPECT_EQ(terminal, 0);
    prev_x = obs[0];
  }
}

TEST(OdeMotors, ActuationDelayTakesTheObservationEarly) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_delay");
  // T = 0.1, N = 10, d = 0.03: rest part 7 sub-steps of 0.01, delay part 3 of 0.01.
  auto tree = build_ode(write_scene(dir, "sled.xml", sled("0.03")));
  Environment* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  double reward;
  int terminal;
  env->step(Vector::Constant(1, 1.5), &obs, &reward, &terminal);
  const double a = 1.5, h = 0.01;
  EXPECT_NEAR(obs[1], a * h * 7, 1e-12);  // observed 0.03 s before the end of the step
  env->step(Vector::Constant(1, 0), &obs, &reward, &terminal);
  EXPECT_NEAR(obs[1], a * h * 10, 1e-12);  // the new (zero) command acts 0.03 s later
}

// A free body without gravity: the anchor-force actuator pushes along x, an external force
// along z; both follow the semi-implicit Euler formula exactly.
TEST(OdeMotors, AnchorForceActuatorAndExternalForce) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_free_body");
  const std::string xml = R"(<configuration><ode>
  <steptime>0.1</steptime><subsamplingfactor>10</subsamplingfactor>
  <object><name>robot</name>
    <body><name>b</name><mass>4</mass><IXX>1</IXX><IYY>1</IYY><IZZ>1</IZZ>
      <CMX>0.1</CMX><anchor><name>c</name><x>0.1</x></anchor></body>
    <externalforce><bodyname>b</bodyname><forceX>0</forceX><forceY>0</forceY><forceZ>2</forceZ>
      <bodyX>0.1</bodyX><bodyY>0</bodyY><bodyZ>0</bodyZ></externalforce>
  </object></ode>
  <policy>
    <statevar><expression>robot.b.x</expression><min>-1</min><max>1</max></statevar>
    <statevar><expression>robot.b.z</expression><min>-1</min><max>1</max></statevar>
    <statevar><expression>robot.b.orientation.w</expression><min>-1</min><max>1</max></statevar>
    <actionvar><variable>robot.b.c.x</variable><expression>x</expression>
      <min>-1</min><max>1</max></actionvar>
  </policy></configuration>)";
  auto tree = build_ode(write_scene(dir, "free.xml", xml));
  Environment* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);  // one step with zero command: only the external force acts
  const double h = 0.01, az = 2.0 / 4;
  EXPECT_NEAR(obs[0], 0, 1e-12);
  EXPECT_NEAR(obs[1], az * h * h * 10 * 11 / 2, 1e-12);
  double reward;
  int terminal;
  env->step(Vector::Constant(1, 8), &obs, &reward, &terminal);
  const double ax = 8.0 / 4;
  EXPECT_NEAR(obs[0], ax * h * h * 10 * 11 / 2, 1e-12);
  EXPECT_NEAR(obs[1], az * h * h * 20 * 21 / 2, 1e-12);
  EXPECT_NEAR(obs[2], 1, 1e-12);  // forces at the centre of mass do not rotate it
}

// A body on a hinge without gravity: J w' = eta G k (V - G k w) / R with V clipped to the
// supply voltage, so w(t) = w_inf (1 - exp(-t / tau)), w_inf = V / (G k),
// tau = J R / (eta (G k)^2).
TEST(OdeMotors, ServoFollowsTheDcMotorEquation) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_servo");
  const std::string xml = R"(<configuration><ode>
  <steptime>0.05</steptime><subsamplingfactor>500</subsamplingfactor>
  <anchor><name>o</name></anchor>
  <object><name>robot</name>
    <body><name>disc</name><mass>1</mass><IXX>0.002</IXX><IYY>0.002</IYY><IZZ>0.004</IZZ>
      <anchor><name>c</name></anchor></body>
    <joint><name>shaft</name><type>hinge</type>
      <anchor1><bodyname>disc</bodyname><anchorname>c</anchorname></anchor1>
      <anchor2><bodyname>world</bodyname><anchorname>o</anchorname></anchor2>
      <axisX>0</axisX><axisY>0</axisY><axisZ>1</axisZ>
      <motor><type>dynamixel</type><torqueconstant>0.02</torqueconstant>
        <terminalresistance>2</terminalresistance><gearboxratio>5</gearboxratio>
        <gearboxefficiency>0.8</gearboxefficiency><supplyvoltage>4</supplyvoltage></motor>
    </joint>
  </object></ode>
  <policy>
    <statevar><expression>robot.shaft.anglerate</expression><min>-1</min><max>1</max></statevar>
    <statevar><expression>robot.shaft.voltage</expression><min>-1</min><max>1</max></statevar>
    <actionvar><variable>robot.shaft.voltage</variable><expression>x</expression>
      <min>-4</min><max>4</max></actionvar>
  </policy></configuration>)";
  auto tree = build_ode(write_scene(dir, "servo.xml", xml));
  Environment* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  const double gk = 5 * 0.02, w_inf = 4 / gk, tau = 0.004 * 2 / (0.8 * gk * gk);
  for (int step = 1; step <= 10; ++step) {
    double reward;
    int terminal;
    env->step(Vector::Constant(1, 6), &obs, &reward, &terminal);  // clipped to 4 V
    const double t = 0.05 * step;
    EXPECT_NEAR(obs[0], w_inf * (1 - std::exp(-t / tau)), 2e-3 * w_inf) << t;
    EXPECT_EQ(obs[1], 6);  // the voltage sensor reports the unclipped command
  }
}

// A ball dropped on a floor: no contact in the air, then it rests on the floor (penetration
// m g / K for the K-D contact); without a collision pair it falls through.
std::string ball_scene(bool collide) {
  return std::string(R"(<configuration>
  <constants><rubber>1</rubber><concrete>2</concrete></constants>
  <ode>
  <steptime>0.02</steptime><subsamplingfactor>20</subsamplingfactor><gravityZ>-9.81</gravityZ>
  <object><name>floor</name>
    <geom><name>ground</name><type>plane</type><material>concrete</material>
      <A>0</A><B>0</B><C>1</C><D>0</D></geom></object>
  <object><name>robot</name>
    <body><name>ball</name><mass>1</mass><IXX>0.004</IXX><IYY>0.004</IYY><IZZ>0.004</IZZ></body>
    <geom><name>skin</name><type>sphere</type><material>rubber</material><radius>0.1</radius>
      <bodyname>ball</bodyname><x>0</x><y>0</y><z>0</z></geom>
    <fixedpoint><bodyname>ball</bodyname><bodyX>0</bodyX><bodyY>0</bodyY><bodyZ>0</bodyZ>
      <worldX>0</worldX><worldY>0</worldY><worldZ>0.5</worldZ></fixedpoint>
  </object>
  <collisions>
    <contact><material1>concrete</material1><material2>rubber</material2><mu>1</mu>
      <K>100000</K><D>1000</D></contact>)") +
         (collide ? "<collision><object1>floor</object1><object2>robot</object2></collision>"
                  : "") +
         R"(</collisions>
  </ode>
  <policy>
    <statevar><expression>robot.ball.z</expression><min>0</min><max>1</max></statevar>
    <statevar><expression>robot.skin.contact</expression><min>0</min><max>1</max></statevar>
  </policy></configuration>)";
}

TEST(OdeContacts, BallComesToRestOnTheFloor) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_ball");
  auto tree = build_ode(write_scene(dir, "ball.xml", ball_scene(true)));
  Environment* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  EXPECT_NEAR(obs[0], 0.5 - 0.5 * 9.81 * 0.02 * 0.02 * 21 / 20, 1e-9);  // fixed point, 1 step
  EXPECT_EQ(obs[1], 0);
  double reward;
  int terminal;
  for (int i = 0; i < 100; ++i) env->step(Vector(), &obs, &reward, &terminal);
  EXPECT_EQ(obs[1], 1);
  EXPECT_NEAR(obs[0], 0.1 - 9.81 / 100000, 2e-4);
  EXPECT_GT(obs[0], 0.09);

  auto through = build_ode(write_scene(dir, "through.xml", ball_scene(false)));
  Environment* env2 = through->get<Environment>("environment");
  env2->start(0, &obs);
  for (int i = 0; i < 100; ++i) env2->step(Vector(), &obs, &reward, &terminal);
  EXPECT_EQ(obs[1], 0);
  EXPECT_LT(obs[0], -1);
}

TEST(OdeSensors, RelativePositionAndOrientation) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_relative");
  const std::string file = override_scene(dir, "cart_pole.xml", "");
  // Replace the policy by sensors of the pole relative to the cart.
  const std::string xml = R"(<configuration>
  <include><filename>)" + scene("cart_pole.xml") +
                          R"(</filename><path>ode</path></include>
  <policy>
    <statevar><expression>robot.pole.z@robot.cart</expression><min>0</min><max>1</max></statevar>
    <statevar><expression>robot.pole.distance@robot.cart</expression><min>0</min><max>1</max></statevar>
    <statevar><expression>robot.pole.elevation@robot.cart</expression><min>0</min><max>1</max></statevar>
    <statevar><expression>robot.pole.orientation.w</expression><min>0</min><max>1</max></statevar>
    <statevar><expression>robot.pole.orientation.y</expression><min>0</min><max>1</max></statevar>
    <statevar><expression>robot.hinge.angle</expression><min>0</min><max>1</max></statevar>
    <actionvar><variable>robot.rail.force</variable><expression>x</expression>
      <min>-1</min><max>1</max></actionvar>
  </policy></configuration>)";
  auto tree = build_ode(write_scene(dir, "rel.xml", xml));
  Environment* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  EXPECT_NEAR(obs[0], -0.5, 1e-9);
  EXPECT_NEAR(obs[1], 0.5, 1e-9);
  EXPECT_NEAR(obs[2], -M_PI / 2, 1e-9);
  EXPECT_NEAR(obs[3], 1, 1e-9);
  double reward;
  int terminal;
  for (int i = 0; i < 5; ++i) env->step(Vector::Constant(1, 10), &obs, &reward, &terminal);
  // The pole swings (hinge angle psi about +y); its quaternion is (cos(psi/2), 0, sin(psi/2), 0)
  // and its centre stays 0.5 m from the pivot at the cart's centre.
  const double psi = obs[5];
  EXPECT_GT(std::abs(psi), 0.1);
  EXPECT_NEAR(obs[1], 0.5, 1e-3);
  EXPECT_NEAR(std::abs(obs[3]), std::cos(psi / 2), 1e-3);
  EXPECT_NEAR(std::abs(obs[4]), std::abs(std::sin(psi / 2)), 1e-3);
}

// --- Randomisation ---------------------------------------------------------------------------

std::vector<double> start_angles(uint64_t seed, int randomize, int episodes) {
  const std::string dir = testing::temp_dir("ode_random_" + std::to_string(seed));
  std::string text = hanging_pole("", statevar("robot.hinge.angle", "-1", "1"));
  text.replace(text.find("<angle>0</angle>"), 16, "<angle>x*0.4 - 0.2</angle>");
  auto tree = build_ode(write_scene(dir, "random.xml", text), randomize, seed);
  Environment* env = tree->get<Environment>("environment");
  std::vector<double> out;
  Observation obs;
  for (int i = 0; i < episodes; ++i) {
    env->start(0, &obs);
    out.push_back(obs[0]);
  }
  return out;
}

TEST(OdeRandomize, StartsAreReproducibleAndDrawnFromTheObjectsStream) {
  SKIP_WITHOUT_ODE();
  // Without randomisation every episode starts at the load-time pose (hinge angle 0), observed
  // one control step later: the same small angle each time.
  const auto fixed = start_angles(1, 0, 3);
  for (double a : fixed) {
    EXPECT_EQ(a, fixed[0]);
    EXPECT_LT(std::abs(a), 1e-3);
  }
  // With it, starts differ per episode, repeat for the same seed and change with the seed.
  const auto a = start_angles(1, 1, 4), b = start_angles(1, 1, 4), c = start_angles(2, 1, 4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT(std::abs(a[i]), 0.45);  // difference of two draws in [-0.2, 0.2], one step later
    if (i > 0) {
      EXPECT_NE(a[i], a[i - 1]);
    }
  }
}

// --- Episodes do not carry state -------------------------------------------------------------

// One episode of at most `max_steps` steps with uniformly random actions from Rng(action_seed):
// every observation element and reward, in order.
std::vector<double> episode_values(Environment* env, uint64_t action_seed, double amax,
                                   int max_steps) {
  Rng rng(action_seed);
  Observation obs;
  env->start(0, &obs);
  std::vector<double> out(obs.v.data(), obs.v.data() + obs.v.size());
  int terminal = 0;
  for (int k = 0; k < max_steps && terminal == 0; ++k) {
    double reward = 0;
    env->step(Vector::Constant(1, rng.uniform(-amax, amax)), &obs, &reward, &terminal);
    out.insert(out.end(), obs.v.data(), obs.v.data() + obs.v.size());
    out.push_back(reward);
  }
  out.push_back(terminal);
  return out;
}

// Without randomisation every episode starts from the same world: the same actions give
// bit-identical episodes, whether the episode is the first after loading or follows episodes
// that drove the system elsewhere (actions 5x beyond the range; in the robot scene the poles
// fall and the wheel hits the floor differently). Nothing of the ODE world (bodies, joints,
// motors, contact joints, the collision spaces) leaks from one episode into the next, so every
// episode is the same amount of work.
TEST(OdeEpisodes, TheSameActionsGiveBitIdenticalEpisodesAfterOtherEpisodes) {
  SKIP_WITHOUT_ODE();
  struct Case {
    const char* xml;
    double amax;
    int steps;
  };
  for (const Case& c :
       {Case{"pendulum.xml", 3, 100}, Case{"cart_pole.xml", 15, 200}, Case{"robot.xml", 3, 100}}) {
    SCOPED_TRACE(c.xml);
    auto tree = build_ode(c.xml, 0, 5);
    Environment* env = tree->get<Environment>("environment");
    const std::vector<double> first = episode_values(env, 11, c.amax, c.steps);
    EXPECT_GT(first.size(), 20u);
    for (int round = 0; round < 3; ++round) {
      const std::vector<double> other = episode_values(env, 100 + round, 5 * c.amax, c.steps);
      EXPECT_NE(other, first);
      const std::vector<double> again = episode_values(env, 11, c.amax, c.steps);
      ASSERT_EQ(again.size(), first.size()) << "round " << round;
      size_t differ = 0;
      for (size_t i = 0; i < first.size(); ++i) differ += again[i] != first[i];
      EXPECT_EQ(differ, 0u) << "round " << round << ": values differing from the first episode";
    }
  }
}

// A control step allocates nothing after the first ones (hot paths do not allocate per step):
// ODE's step memory, the contact joint group and the expressions reuse their buffers, so a long
// run does not grow its heap, also in the robot scene whose contacts change from step to step.
// (start() does allocate: the assembly keeps its bookkeeping in maps.)
TEST(OdeEpisodes, StepsDoNotAllocate) {
  SKIP_WITHOUT_ODE();
  if (!testing::allocation_counting_available()) GTEST_SKIP() << "no allocation counting here";
  for (const char* xml : {"pendulum.xml", "cart_pole.xml", "robot.xml"}) {
    SCOPED_TRACE(xml);
    auto tree = build_ode(xml, 1, 5);
    Environment* env = tree->get<Environment>("environment");
    Observation obs;
    env->start(0, &obs);
    Rng rng(3);
    int terminal = 0;
    double reward = 0;
    Vector action(1);
    size_t n = 0;
    for (int k = 0; k < 300; ++k) {
      if (terminal != 0) env->start(0, &obs);
      action[0] = rng.uniform(-3, 3);
      if (k < 2) {  // the first steps may size buffers
        env->step(action, &obs, &reward, &terminal);
        continue;
      }
      testing::start_counting_allocations();
      env->step(action, &obs, &reward, &terminal);
      n += testing::stop_counting_allocations();
    }
    EXPECT_EQ(n, 0u);
  }
}

}  // namespace
}  // namespace grl

namespace grl {
namespace {

// --- The default scene: a wheeled double inverted pendulum with floor contacts -----------------

TEST(OdeRobotScene, IsTheDefaultAndPolesFallWithoutControl) {
  SKIP_WITHOUT_ODE();
  auto tree = testing::build("environment:\n  type: environment/ode\n");
  EXPECT_EQ(provided(*tree, "environment/observation_dims")[0], 4);
  EXPECT_EQ(provided(*tree, "environment/action_max"), Vector::Constant(1, 3));
  EXPECT_EQ(provided(*tree, "environment/reward_min"), Vector::Constant(1, -100));
  Environment* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  EXPECT_NEAR(obs[0], M_PI, 0.05);  // upright (tilted by < 0.025 pi), one step after loading
  EXPECT_NEAR(obs[2], M_PI, 0.05);
  int steps = 0, terminal = 0;
  double reward = 0;
  while (terminal == 0) {
    env->step(Vector::Zero(1), &obs, &reward, &terminal);
    ++steps;
    if (terminal == 0) {
      EXPECT_EQ(reward, 1);
    }
  }
  EXPECT_EQ(terminal, kAbsorbing);
  EXPECT_EQ(reward, -100);
  EXPECT_LT(steps, 400);  // fell before the 20 s timeout
  const bool beyond =
      std::abs(obs[0] - M_PI) >= 0.45 * M_PI || std::abs(obs[2] - M_PI) >= 0.45 * M_PI;
  EXPECT_TRUE(beyond);
}

// Random torques with randomised starts: the robot stays on its wheel and casters (contacts
// hold it at its height), and nothing becomes NaN.
TEST(OdeRobotScene, RandomTorquesKeepTheRobotOnTheFloor) {
  SKIP_WITHOUT_ODE();
  const std::string dir = testing::temp_dir("ode_robot");
  // The same world with the base height, the tyre's contact flag and pole 1's angle observed.
  auto tree = build_ode(write_scene(dir, "robot_plus.xml", R"(<configuration>
  <constants><pi>2*acos(0)</pi></constants>
  <include><filename>)" + scene("robot.xml") + R"(</filename><path>ode</path></include>
  <policy>
    <statevar><expression>robot.base.z</expression><min>0</min><max>1</max></statevar>
    <statevar><expression>robot.tyre.contact</expression><min>0</min><max>1</max></statevar>
    <statevar><expression>robot.hinge1.angle</expression><min>-pi</min><max>pi</max></statevar>
    <actionvar><variable>robot.wheelaxle.torque</variable><expression>x</expression>
      <min>-3</min><max>3</max></actionvar>
    <termination><expression>abs(robot.hinge1.angle) > 0.45*pi</expression></termination>
  </policy></configuration>)"),
                        1, 4);
  Environment* env = tree->get<Environment>("environment");
  Rng rng(9);
  Observation obs;
  int total = 0, in_contact = 0;
  for (int episode = 0; episode < 10; ++episode) {
    env->start(0, &obs);
    int terminal = 0, steps = 0;
    double reward;
    while (terminal == 0 && steps < 100) {
      env->step(Vector::Constant(1, rng.uniform(-3, 3)), &obs, &reward, &terminal);
      ++steps;
      ASSERT_TRUE(obs.v.allFinite());
      EXPECT_NEAR(obs[0], 0.1, 0.005) << episode << " " << steps;
      ++total;
      in_contact += obs[1] == 1;
    }
  }
  // The soft tyre may leave the floor for a moment under a sudden torque reversal.
  EXPECT_GT(in_contact, 0.95 * total);
}

}  // namespace
}  // namespace grl
