// Environment visualizations (manual Z.1-Z.4, Z.8-Z.10, Z.15, Z.16, Z.18): each draws the state
// published by a `signal/vector` (normally experiment/environment/state of environment/modeled),
// with the geometry of environment facts sections 1-4 and 7-12.
#include <algorithm>
#include <cmath>

#include "grl/signals/signal.h"
#include "grl/visualizations/visualization.h"

namespace grl {
namespace {

using namespace colors;

// Copies the state signal in update(); draws a grey field until a state of at least `min_size`
// entries has been published.
class StateVisualization : public Visualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config,
                      const std::string& what) {
    config->push_back(CRP::Obj("state", "signal/vector", what + " state to visualize"));
  }

  void configure(Configuration& config) override {
    signal_ = &config.require<VectorSignal>("state");
    attach();
  }

 protected:
  virtual size_t min_size() const = 0;
  virtual void draw_state(Canvas& canvas, const Vector& s) = 0;

  void update() override { signal_->get(&state_); }
  void draw(Canvas& canvas) override {
    canvas.clear(kWhite);
    if (static_cast<size_t>(state_.size()) < min_size()) {
      canvas.view(0, 0, 1, 1);
      canvas.rectangle({0, 0}, {1, 1}, kLightGrey);
      return;
    }
    draw_state(canvas, state_);
  }

  VectorSignal* signal_ = nullptr;
  Vector state_;
};

constexpr double kPi = 3.14159265358979323846;

// Z.9: one link from the origin to a mass at unit distance, at screen angle pi/2 - theta, so
// theta = 0 points straight up (config facts 6).
class PendulumVisualization : public StateVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    StateVisualization::request(role, config, "Pendulum");
  }

 protected:
  size_t min_size() const override { return 1; }
  void draw_state(Canvas& c, const Vector& s) override {
    c.view_fit(-1.25, -1.25, 1.25, 1.25);
    const double a = kPi / 2 - s[0];
    const Point2 end{std::cos(a), std::sin(a)};
    c.line({0, 0}, end, kBlue, 0.05 * c.height());
    c.circle(end, 0.12, kRed);
    c.circle({0, 0}, 0.05, kBlack);
  }
};

// Z.3: state [x, theta, ...]; a cart on the track |x| <= 2.4 and a pole of length 1 (2 l),
// theta = 0 upright.
class CartPoleVisualization : public StateVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    StateVisualization::request(role, config, "Cart-pole");
  }
  double aspect() const override { return 2; }

 protected:
  size_t min_size() const override { return 2; }
  void draw_state(Canvas& c, const Vector& s) override {
    c.view_fit(-2.8, -0.5, 2.8, 1.3);
    draw_track(c);
    const Point2 top{s[0], 0.1};
    c.rectangle({s[0] - 0.2, -0.1}, {s[0] + 0.2, 0.1}, kBrown);
    const Point2 end{s[0] + std::sin(s[1]), 0.1 + std::cos(s[1])};
    c.line(top, end, kBlue, 0.025 * c.height());
    c.circle(top, 0.03, kBlack);
  }

 public:
  static void draw_track(Canvas& c) {
    c.line({-2.6, -0.1}, {2.6, -0.1}, kBlack, 2);
    c.line({-2.4, -0.25}, {-2.4, 0.05}, kRed, 2);
    c.line({2.4, -0.25}, {2.4, 0.05}, kRed, 2);
  }
};

// Z.2: state [x, theta1, theta2, ...], both angles absolute (0 upright), poles of length 0.6.
class CartDoublePoleVisualization : public StateVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    StateVisualization::request(role, config, "Cart-double-pole");
  }
  double aspect() const override { return 2; }

 protected:
  size_t min_size() const override { return 3; }
  void draw_state(Canvas& c, const Vector& s) override {
    c.view_fit(-2.8, -0.5, 2.8, 1.4);
    CartPoleVisualization::draw_track(c);
    c.rectangle({s[0] - 0.2, -0.1}, {s[0] + 0.2, 0.1}, kBrown);
    const Point2 base{s[0], 0.1};
    const Point2 p1{base.x + 0.6 * std::sin(s[1]), base.y + 0.6 * std::cos(s[1])};
    const Point2 p2{p1.x + 0.6 * std::sin(s[2]), p1.y + 0.6 * std::cos(s[2])};
    c.line(base, p1, kBlue, 0.025 * c.height());
    c.line(p1, p2, kGreen, 0.025 * c.height());
    c.circle(base, 0.03, kBlack);
    c.circle(p1, 0.03, kBlack);
  }
};

// Z.1: state [theta1, theta2, ...]; theta1 = 0 hangs down, theta2 relative; links of length 1.
class AcrobotVisualization : public StateVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    StateVisualization::request(role, config, "Acrobot");
  }

 protected:
  size_t min_size() const override { return 2; }
  void draw_state(Canvas& c, const Vector& s) override {
    c.view_fit(-2.2, -2.2, 2.2, 2.2);
    const Point2 p1{std::sin(s[0]), -std::cos(s[0])};
    const Point2 p2{p1.x + std::sin(s[0] + s[1]), p1.y - std::cos(s[0] + s[1])};
    c.line({-2.2, 1}, {2.2, 1}, kLightGrey, 1);  // height the tip must reach when swinging up
    c.line({0, 0}, p1, kBlue, 0.03 * c.height());
    c.line(p1, p2, kGreen, 0.03 * c.height());
    c.circle({0, 0}, 0.06, kBlack);
    c.circle(p1, 0.06, kBlack);
  }
};

// Z.4: state [theta, phi, theta', phi', stance_changed, stance_foot_x, ...] (environment facts 9),
// drawn in the slope's frame around the hip: hip = (foot_x - sin theta, cos theta), swing foot =
// hip + (sin(theta - phi), -cos(theta - phi)).
class CompassWalkerVisualization : public StateVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    StateVisualization::request(role, config, "Compass walker");
  }
  double aspect() const override { return 1.5; }

 protected:
  size_t min_size() const override { return 6; }
  void draw_state(Canvas& c, const Vector& s) override {
    const Point2 foot{s[5], 0};
    const Point2 hip{s[5] - std::sin(s[0]), std::cos(s[0])};
    const Point2 swing{hip.x + std::sin(s[0] - s[1]), hip.y - std::cos(s[0] - s[1])};
    c.view_fit(hip.x - 1.8, -0.4, hip.x + 1.8, 1.6);
    c.rectangle({hip.x - 3, -0.4}, {hip.x + 3, 0}, kLightGrey);
    for (double x = std::floor(hip.x - 3); x <= hip.x + 3; x += 0.5)
      c.line({x, 0}, {x, -0.08}, kGrey, 1);
    c.line(hip, foot, kBlue, 0.02 * c.height());
    c.line(hip, swing, kGreen, 0.02 * c.height());
    c.circle(hip, 0.07, kRed);
  }
};

// Z.8: state [x, y, theta, ...]; a bar of length 2 l = 0.2 with the two rotors (u1 left, u2 right)
// in the box |x|, |y| <= 1, plus the obstacle of environment facts 10 when `obstacle` is set.
class Flyer2dVisualization : public StateVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    StateVisualization::request(role, config, "2D flyer");
    config->push_back(CRP::Int("obstacle", "Draw the obstacle of dynamics/flyer2d", 0).range(0, 1));
  }
  void configure(Configuration& config) override {
    obstacle_ = config.get<int>("obstacle") != 0;
    StateVisualization::configure(config);
  }

 protected:
  size_t min_size() const override { return 3; }
  void draw_state(Canvas& c, const Vector& s) override {
    c.view_fit(-1.1, -1.1, 1.1, 1.1);
    c.frame({-1, -1}, {1, 1}, kBlack, 2);
    if (obstacle_) c.rectangle({-0.4, -0.3}, {0.1, -0.2}, kGrey);
    c.circle({0, 0}, 0.02, kGreen);                         // regulator goal
    const double ax = std::cos(s[2]), ay = std::sin(s[2]);  // body axis
    const Point2 left{s[0] - 0.1 * ax, s[1] - 0.1 * ay}, right{s[0] + 0.1 * ax, s[1] + 0.1 * ay};
    c.line(left, right, kBlue, 0.015 * c.height());
    const double ux = -ay * 0.05, uy = ax * 0.05;  // thrust direction
    c.line(left, {left.x + ux, left.y + uy}, kRed, 3);
    c.line(right, {right.x + ux, right.y + uy}, kRed, 3);
  }

 private:
  bool obstacle_ = false;
};

// Z.10: state [x, y, ...]; the plate [0, 1]^2 with the obstacles of maze 0 or 1 (environment
// facts 8) and the goal (0.9, 0.9) with its default tolerance.
class PinballVisualization : public StateVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    StateVisualization::request(role, config, "Pinball");
    config->push_back(CRP::Int("maze", "Maze ID (as model/pinball)", 0).range(0, 1));
    config->push_back(CRP::Double("radius", "Ball radius", 0.01).min(0));
  }
  void configure(Configuration& config) override {
    maze_ = config.get<int>("maze");
    radius_ = config.get<double>("radius");
    StateVisualization::configure(config);
  }

 protected:
  size_t min_size() const override { return 2; }
  void draw_state(Canvas& c, const Vector& s) override {
    c.view_fit(-0.05, -0.05, 1.05, 1.05);
    c.frame({0, 0}, {1, 1}, kBlack, 2);
    if (maze_ == 0) {
      c.rectangle({0.2, 0}, {0.4, 0.8}, kGrey);
      c.rectangle({0.6, 0.2}, {0.8, 1.0}, kGrey);
    } else {
      c.polygon({{0.2, 0}, {0.3, 0}, {0.3, 0.7}, {0.5, 0.7}, {0.5, 0.8}, {0.2, 0.8}}, kGrey);
      c.polygon({{0.5, 0.2}, {0.8, 0.2}, {0.8, 1.0}, {0.7, 1.0}, {0.7, 0.3}, {0.5, 0.3}}, kGrey);
    }
    c.rectangle({0.85, 0.85}, {0.95, 0.95}, {0.7, 0.95, 0.7});
    c.circle({s[0], s[1]}, std::max(radius_, 0.015), kRed);
  }

 private:
  int maze_ = 0;
  double radius_ = 0.01;
};

// Z.15: state [x_cm, y_cm, theta_1..theta_d, v_cm (2), theta'_1..theta'_d, t] (environment facts
// 11): unit segments from the nose, segment i along its absolute angle, placed so the mean of the
// segment centres is the centre of mass. The target is the origin.
class SwimmerVisualization : public StateVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    StateVisualization::request(role, config, "Swimmer");
  }

 protected:
  size_t min_size() const override { return 9; }  // 3 segments
  void draw_state(Canvas& c, const Vector& s) override {
    const int d = static_cast<int>((s.size() - 1) / 2) - 2;
    points_.assign(static_cast<size_t>(d + 1), Point2{});
    double mx = 0, my = 0;
    for (int i = 0; i < d; ++i) {
      points_[i + 1] = {points_[i].x + std::cos(s[2 + i]), points_[i].y + std::sin(s[2 + i])};
      mx += (points_[i].x + points_[i + 1].x) / 2 / d;
      my += (points_[i].y + points_[i + 1].y) / 2 / d;
    }
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    for (Point2& p : points_) {
      p.x += s[0] - mx;
      p.y += s[1] - my;
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y),
      y1 = std::max(y1, p.y);
    }
    c.view_fit(x0 - 1, y0 - 1, x1 + 1, y1 + 1);
    c.circle({0, 0}, 0.3, kGreen);
    c.polyline(points_, kBlue, 0.02 * c.height());
    c.circle(points_[0], 0.15, kRed);  // nose
  }

 private:
  std::vector<Point2> points_;
};

// Z.16: state [alpha1, alpha2, ...], seen from above; link 1 of 0.4 m at phi1 = alpha1 + pi/2,
// link 2 of 0.4 m at phi1 + alpha2 (environment facts 12).
class TlmVisualization : public StateVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    StateVisualization::request(role, config, "Two-link manipulator");
  }

 protected:
  size_t min_size() const override { return 2; }
  void draw_state(Canvas& c, const Vector& s) override {
    c.view_fit(-0.9, -0.9, 0.9, 0.9);
    const double phi1 = s[0] + kPi / 2;
    const Point2 p1{0.4 * std::cos(phi1), 0.4 * std::sin(phi1)};
    const Point2 p2{p1.x + 0.4 * std::cos(phi1 + s[1]), p1.y + 0.4 * std::sin(phi1 + s[1])};
    c.line({0, 0}, p1, kBlue, 0.03 * c.height());
    c.line(p1, p2, kGreen, 0.03 * c.height());
    c.circle({0, 0}, 0.03, kBlack);
    c.circle(p1, 0.03, kBlack);
    c.circle(p2, 0.02, kRed);
  }
};

// Z.18: state [X, Y, ...] on the 10 x 7 grid, columns shaded by wind strength, goal (7, 3).
class WindyVisualization : public StateVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    StateVisualization::request(role, config, "Windy gridworld");
  }
  double aspect() const override { return 10.0 / 7.0; }

 protected:
  size_t min_size() const override { return 2; }
  void draw_state(Canvas& c, const Vector& s) override {
    static const int kWind[10] = {0, 0, 0, 1, 1, 1, 2, 2, 1, 0};
    c.view_fit(0, 0, 10, 7);
    for (int x = 0; x < 10; ++x) {
      const double shade = 1 - 0.15 * kWind[x];
      c.rectangle({static_cast<double>(x), 0}, {x + 1.0, 7}, {shade, shade, 1});
    }
    c.rectangle({7, 3}, {8, 4}, {0.6, 0.9, 0.6});
    for (int x = 0; x <= 10; ++x)
      c.line({static_cast<double>(x), 0}, {static_cast<double>(x), 7}, kGrey, 1);
    for (int y = 0; y <= 7; ++y)
      c.line({0, static_cast<double>(y)}, {10, static_cast<double>(y)}, kGrey, 1);
    const double x = std::clamp(std::round(s[0]), 0.0, 9.0),
                 y = std::clamp(std::round(s[1]), 0.0, 6.0);
    c.circle({x + 0.5, y + 0.5}, 0.35, kRed);
  }
};

GRL_REGISTER_TYPE(Detaching<PendulumVisualization>, "visualization/pendulum",
                  "Pendulum visualization");
GRL_REGISTER_TYPE(Detaching<CartPoleVisualization>, "visualization/cart_pole",
                  "Cart-pole visualization");
GRL_REGISTER_TYPE(Detaching<CartDoublePoleVisualization>, "visualization/cart_double_pole",
                  "Cart-double-pole visualization");
GRL_REGISTER_TYPE(Detaching<AcrobotVisualization>, "visualization/acrobot",
                  "Acrobot visualization");
GRL_REGISTER_TYPE(Detaching<CompassWalkerVisualization>, "visualization/compass_walker",
                  "Compass walker visualization");
GRL_REGISTER_TYPE(Detaching<Flyer2dVisualization>, "visualization/flyer2d",
                  "2D flyer visualization");
GRL_REGISTER_TYPE(Detaching<PinballVisualization>, "visualization/pinball",
                  "Pinball visualization");
GRL_REGISTER_TYPE(Detaching<SwimmerVisualization>, "visualization/swimmer",
                  "Swimmer visualization");
GRL_REGISTER_TYPE(Detaching<TlmVisualization>, "visualization/tlm",
                  "Two-link manipulator visualization");
GRL_REGISTER_TYPE(Detaching<WindyVisualization>, "visualization/windy",
                  "Windy gridworld visualization");

}  // namespace
}  // namespace grl
