// Visualizations rendered headless: environment geometry, field statistics of known functions,
// the visualizer requirement, and that drawing never changes learning results.
#include "grl/visualizations/visualization.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <thread>

#include "grl/core/pause.h"
#include "grl/policies/policy.h"
#include "grl/signals/signal.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

// A mapping with a known analytic output, for field statistics.
class FunctionMapping : public Mapping {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(
        CRP::Str("function", "Which function", "x0").options({"x0", "x0-x1", "x0*x2", "x1"}));
  }
  void configure(Configuration& config) override {
    function_ = config.get<std::string>("function");
  }
  double read(const Vector& x, Vector* out) override {
    out->resize(1);
    if (function_ == "x0") (*out)[0] = x[0];
    if (function_ == "x1") (*out)[0] = x[1];
    if (function_ == "x0-x1") (*out)[0] = x[0] - x[1];
    if (function_ == "x0*x2") (*out)[0] = x[0] * x[2];
    ++calls;
    return (*out)[0];
  }
  std::string function_;
  std::atomic<int> calls{0};
};
GRL_REGISTER_TYPE(FunctionMapping, "mapping/test/function", "Known functions (test only)");

struct Mean {
  double r = 0, g = 0, b = 0;
};

Mean mean_colour(const RasterCanvas& c, int x0, int y0, int x1, int y1) {
  Mean m;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++n) {
      const uint8_t* p = c.pixel(x, y);
      m.r += p[0] / 255.0, m.g += p[1] / 255.0, m.b += p[2] / 255.0;
    }
  m.r /= n, m.g /= n, m.b /= n;
  return m;
}

Visualization* visualization(ConfigTree& tree, const std::string& path) {
  auto* v = dynamic_cast<Visualization*>(tree.find(path));
  EXPECT_NE(v, nullptr) << path;
  return v;
}

const char* kVisualizer = "visualizer: {type: visualizer/file, interval: 0, output: ''}\n";

TEST(Visualizations, NeedAVisualizerConfiguredBeforeThem) {
  const std::string e = build_error(
      "s: {type: signal/vector}\n"
      "visualization: {type: visualization/pendulum, state: s}\n");
  EXPECT_TRUE(contains(e, "visualization: visualization/pendulum requires a configured visualizer"))
      << e;
  EXPECT_TRUE(contains(e, "visualizer/file")) << e;
}

TEST(Visualizations, PendulumPoleIsWhereTheAngleSays) {
  auto tree = build(std::string(kVisualizer) +
                    "s: {type: signal/vector}\n"
                    "visualization: {type: visualization/pendulum, state: s}\n");
  auto* signal = tree->get<VectorSignal>("s");
  Visualization* v = visualization(*tree, "visualization");
  RasterCanvas c(200, 200);
  auto colour_at = [&](double x, double y) {
    double px, py;
    c.to_pixel({x, y}, &px, &py);
    const uint8_t* p = c.pixel(static_cast<int>(px), static_cast<int>(py));
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  const std::array<int, 3> pole{26, 51, 217}, mass{217, 26, 26}, white{255, 255, 255};
  // theta = 0: straight up.
  Vector s(3);
  s << 0, 0, 0;
  signal->set(s);
  v->render(c);
  EXPECT_EQ(colour_at(0, 0.5), pole);
  EXPECT_EQ(colour_at(0, 1.0), mass);
  EXPECT_EQ(colour_at(0, -0.5), white);
  EXPECT_EQ(colour_at(0.5, 0), white);
  // theta = pi/2: screen angle 0, pointing right.
  s[0] = M_PI / 2;
  signal->set(s);
  v->render(c);
  EXPECT_EQ(colour_at(0.5, 0), pole);
  EXPECT_EQ(colour_at(1.0, 0), mass);
  EXPECT_EQ(colour_at(0, 0.5), white);
  // theta = pi: hanging down. theta = -pi/4: up and to the left.
  s[0] = M_PI;
  signal->set(s);
  v->render(c);
  EXPECT_EQ(colour_at(0, -0.6), pole);
  EXPECT_EQ(colour_at(0, 0.6), white);
  s[0] = -M_PI / 4;
  signal->set(s);
  v->render(c);
  EXPECT_EQ(colour_at(-0.4, 0.4), pole);
  EXPECT_EQ(colour_at(0.4, 0.4), white);
}

TEST(Visualizations, LinearFieldHasTheMeanColourOfTheJetRamp) {
  // A function whose values are uniform over the field: the jet ramp's mean colour is
  // (1/2, 2/3, 1/2) (integrate its three piecewise linear channels over [0, 1]).
  auto tree =
      build(std::string(kVisualizer) +
            "f: {type: mapping/test/function, function: x0}\n"
            "visualization: {type: visualization/field/mapping, mapping: f, field_dims: [0, 1],\n"
            "  input_min: [0, 0], input_max: [1, 1], points: 4096}\n");
  RasterCanvas c(128, 128);
  visualization(*tree, "visualization")->render(c);
  const Mean m = mean_colour(c, 0, 0, 128, 128);
  EXPECT_NEAR(m.r, 0.5, 0.02);
  EXPECT_NEAR(m.g, 2.0 / 3, 0.02);
  EXPECT_NEAR(m.b, 0.5, 0.02);
  // Increasing to the right: the left edge is blue, the right edge red, every row alike.
  const Mean left = mean_colour(c, 0, 0, 2, 128), right = mean_colour(c, 126, 0, 128, 128);
  EXPECT_GT(left.b, 0.95);
  EXPECT_LT(left.r, 0.05);
  EXPECT_GT(right.r, 0.95);
  EXPECT_LT(right.b, 0.05);
  const Mean top = mean_colour(c, 0, 0, 128, 2), bottom = mean_colour(c, 0, 126, 128, 128);
  EXPECT_NEAR(top.r, bottom.r, 1e-9);
  EXPECT_NEAR(top.b, bottom.b, 1e-9);
  // 4096 points over 2 dimensions: a 64 x 64 grid.
  EXPECT_EQ(tree->get<FunctionMapping>("f")->calls.load(), 64 * 64);
}

TEST(Visualizations, FieldGradientFollowsTheFunction) {
  // x0 - x1 on [0,1]^2: lowest (blue) top left, highest (red) bottom right (y points up).
  auto tree = build(std::string(kVisualizer) +
                    "f: {type: mapping/test/function, function: x0-x1}\n"
                    "visualization: {type: visualization/field/mapping, mapping: f,\n"
                    "  input_min: [0, 0], input_max: [1, 1], points: 1024}\n");
  RasterCanvas c(64, 64);
  visualization(*tree, "visualization")->render(c);
  const Mean tl = mean_colour(c, 0, 0, 4, 4), br = mean_colour(c, 60, 60, 64, 64);
  const Mean tr = mean_colour(c, 60, 0, 64, 4), bl = mean_colour(c, 0, 60, 4, 64);
  EXPECT_GT(tl.b, 0.9);
  EXPECT_LT(tl.r, 0.1);
  EXPECT_GT(br.r, 0.9);
  EXPECT_LT(br.b, 0.1);
  // The two other corners are in the middle of the ramp (greenish), and equal.
  EXPECT_GT(tr.g, 0.8);
  EXPECT_NEAR(tr.g, bl.g, 0.05);
}

TEST(Visualizations, ProjectionCollapsesTheHiddenDimensions) {
  // x0 * x2 with x2 in [-1, 1]: the max over x2 is x0 (increasing to the right), the min is -x0
  // (decreasing), and the mean is 0 everywhere (a uniform field).
  auto render = [](const std::string& projection, RasterCanvas* c) {
    auto tree =
        build(std::string(kVisualizer) +
              "f: {type: mapping/test/function, function: x0*x2}\n"
              "visualization: {type: visualization/field/mapping, mapping: f, projection: " +
              projection + ",\n  input_min: [0, 0, -1], input_max: [1, 1, 1], points: 4096}\n");
    visualization(*tree, "visualization")->render(*c);
  };
  RasterCanvas max(64, 64), min(64, 64), mean(64, 64);
  render("max", &max);
  render("min", &min);
  render("mean", &mean);
  EXPECT_GT(mean_colour(max, 60, 0, 64, 64).r, 0.9);
  EXPECT_GT(mean_colour(max, 0, 0, 4, 64).b, 0.9);
  EXPECT_GT(mean_colour(min, 0, 0, 4, 64).r, 0.9);
  EXPECT_GT(mean_colour(min, 60, 0, 64, 64).b, 0.9);
  const Mean a = mean_colour(mean, 0, 0, 4, 4), b = mean_colour(mean, 60, 60, 64, 64);
  EXPECT_NEAR(a.r, b.r, 1e-9);
  EXPECT_NEAR(a.g, b.g, 1e-9);
  EXPECT_NEAR(a.b, b.b, 1e-9);
}

TEST(Visualizations, FieldResolutionFollowsTheManualRule) {
  // n = 4 ceil(points^(1/d) / 4) per dimension: 1000 points over 3 dims -> 12^3.
  auto tree = build(std::string(kVisualizer) +
                    "f: {type: mapping/test/function, function: x0*x2}\n"
                    "visualization: {type: visualization/field/mapping, mapping: f,\n"
                    "  input_min: [0, 0, 0], input_max: [1, 1, 1], points: 1000}\n");
  RasterCanvas c(32, 32);
  visualization(*tree, "visualization")->render(c);
  EXPECT_EQ(tree->get<FunctionMapping>("f")->calls.load(), 12 * 12 * 12);
}

TEST(Visualizations, SliceFixesTheOtherDimensionsAtTheOperatingPoint) {
  // x0 * x2 at x2 = -1: decreasing to the right.
  auto tree = build(
      std::string(kVisualizer) +
      "f: {type: mapping/test/function, function: x0*x2}\n"
      "visualization: {type: visualization/slice, mapping: f, field_dims: [0, 1],\n"
      "  input_min: [0, 0, -1], input_max: [1, 1, 1], operating_point: [0, 0, -1], points: 400}\n");
  RasterCanvas c(40, 40);
  visualization(*tree, "visualization")->render(c);
  EXPECT_EQ(tree->get<FunctionMapping>("f")->calls.load(), 400);
  EXPECT_GT(mean_colour(c, 0, 0, 2, 40).r, 0.9);
  EXPECT_GT(mean_colour(c, 38, 0, 40, 40).b, 0.9);
}

TEST(Visualizations, BadFieldDimensionsAreConfigErrors) {
  const std::string e = build_error(
      std::string(kVisualizer) +
      "f: {type: mapping/test/function}\n"
      "visualization: {type: visualization/field/mapping, mapping: f, field_dims: [0, 5],\n"
      "  input_min: [0, 0], input_max: [1, 1]}\n");
  EXPECT_TRUE(contains(e, "visualization: field_dims entry 5 is not an input dimension (0..1)"))
      << e;
}

TEST(Visualizations, StatePlotDrawsTheSignalHistory) {
  auto tree = build(std::string(kVisualizer) +
                    "s: {type: signal/vector}\n"
                    "visualization: {type: visualization/state, state: s, input_dims: [1],\n"
                    "  input_min: [0], input_max: [1], memory: 11}\n");
  auto* signal = tree->get<VectorSignal>("s");
  Visualization* v = visualization(*tree, "visualization");
  RasterCanvas c(200, 100);
  for (int k = 0; k <= 10; ++k) {
    Vector s(2);
    s << 5, k / 10.0;  // a ramp in dimension 1
    signal->set(s);
    v->render(c);
  }
  // The ramp runs from the bottom left to the top right of the plot box.
  auto colour_at = [&](double x, double y) {
    double px, py;
    c.to_pixel({x, y}, &px, &py);
    const uint8_t* p = c.pixel(static_cast<int>(px), static_cast<int>(py));
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  const std::array<int, 3> line{26, 51, 217}, white{255, 255, 255};
  EXPECT_EQ(colour_at(0.5, 0.5), line);
  EXPECT_EQ(colour_at(0.25, 0.25), line);
  EXPECT_EQ(colour_at(0.25, 0.75), white);
  EXPECT_EQ(colour_at(0.75, 0.25), white);
}

TEST(Visualizations, ModelAccessWaitsForTheLearningLoopsPausePoint) {
  std::atomic<bool> done{false};
  std::atomic<int> counter{0};
  std::thread learner([&] {
    LearningScope scope;
    while (!done) {
      pause_point();
      counter.fetch_add(1, std::memory_order_relaxed);
    }
  });
  while (counter < 1000) std::this_thread::yield();
  for (int i = 0; i < 20; ++i) {
    ModelAccess access;
    const int before = counter;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_EQ(counter, before) << "the learning loop ran while a ModelAccess was held";
  }
  done = true;
  learner.join();
  // Without learning loops access is immediate.
  ModelAccess access;
}

}  // namespace
}  // namespace grl::testing
