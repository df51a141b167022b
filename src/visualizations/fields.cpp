// Function visualizations (manual Z.5-Z.7, Z.11-Z.13): values of a mapping, a value-based policy
// or a representation over a box of states, colour-mapped with the jet ramp after normalising to
// the field's own [min, max] (config facts 6).
//
// Fields are evaluated in the visualizer's thread under a ModelAccess (the learning thread waits
// at its next step boundary), at most every `delay` seconds, so drawing never slows learning by
// more than one evaluation per delay and never changes its results.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "grl/core/io.h"
#include "grl/core/log.h"
#include "grl/core/pause.h"
#include "grl/core/text.h"
#include "grl/policies/policy.h"
#include "grl/projectors/projector.h"
#include "grl/projectors/sample.h"
#include "grl/representations/representation.h"
#include "grl/signals/signal.h"
#include "grl/visualizations/visualization.h"

namespace grl {
namespace {

using Clock = std::chrono::steady_clock;

Vector vec2(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}

// The two shown dimensions, checked against the input size.
void check_dims(const Vector& dims, Eigen::Index inputs, const std::string& path) {
  if (dims.size() != 2)
    throw ConfigError(
        "field_dims must name exactly 2 dimensions, found " + text::format_vector(dims), path);
  for (Eigen::Index i = 0; i < 2; ++i) {
    if (dims[i] < 0 || dims[i] >= static_cast<double>(inputs) || dims[i] != std::floor(dims[i]))
      throw ConfigError("field_dims entry " + text::format_double(dims[i]) +
                            " is not an input dimension (0.." + std::to_string(inputs - 1) + ")",
                        path);
  }
}

// Colour-maps `values` (width x height, row 0 at y0) onto an image of the given box.
Image colour_map(const std::vector<double>& values, int width, int height, double x0, double y0,
                 double x1, double y1, double* lo, double* hi) {
  *lo = kInf;
  *hi = -kInf;
  for (double v : values)
    if (std::isfinite(v)) *lo = std::min(*lo, v), *hi = std::max(*hi, v);
  Image img;
  img.width = width;
  img.height = height;
  img.x0 = x0, img.y0 = y0, img.x1 = x1, img.y1 = y1;
  img.pixels.resize(values.size());
  const double range = *hi > *lo ? *hi - *lo : 1;
  for (size_t i = 0; i < values.size(); ++i)
    img.pixels[i] = std::isfinite(values[i]) ? jet((values[i] - *lo) / range) : colors::kGrey;
  return img;
}

// Base of the evaluated fields: a grid over the input box, updated at most every `delay` seconds.
class GridVisualization : public Visualization {
 public:
  static void request_state(ConfigurationRequest* config) {
    config->push_back(
        CRP::Obj("state", "signal/vector", "Optional current state to overlay").optional());
  }

  void configure(Configuration& config) override {
    dims_ = config.get<Vector>("field_dims");
    min_ = config.get<Vector>("input_min");
    max_ = config.get<Vector>("input_max");
    if (min_.size() != max_.size() || min_.size() < 2)
      throw ConfigError("input_min and input_max must have the same size (at least 2), found " +
                            text::format_vector(min_) + " and " + text::format_vector(max_),
                        path());
    check_dims(dims_, min_.size(), path());
    state_signal_ = config.object<VectorSignal>("state");
    dx_ = static_cast<int>(dims_[0]);
    dy_ = static_cast<int>(dims_[1]);
  }

 protected:
  // Values of the grid (row-major, row 0 at the lowest y) at the given resolution.
  virtual void compute(int resolution_points, std::vector<double>* values, int* width,
                       int* height) = 0;
  virtual int points() const = 0;
  virtual int savepoints() const { return points(); }
  virtual double delay() const { return 0.5; }

  void update() override {
    if (state_signal_) state_signal_->get(&state_);
    const auto now = Clock::now();
    if (!computed_ || fresh() || now - last_ >= std::chrono::duration<double>(delay())) {
      ModelAccess access;
      compute(points(), &values_, &width_, &height_);
      computed_ = true;
      last_ = Clock::now();
    }
  }

  void draw(Canvas& c) override {
    c.clear(colors::kWhite);
    const double x0 = min_[dx_], x1 = max_[dx_], y0 = min_[dy_], y1 = max_[dy_];
    c.view(x0, y0, x1, y1);
    double lo, hi;
    c.image(colour_map(values_, width_, height_, x0, y0, x1, y1, &lo, &hi));
    if (state_.size() > std::max(dx_, dy_)) {
      const double r = 0.015 * (x1 - x0);
      c.circle({state_[dx_], state_[dy_]}, 1.6 * r, colors::kBlack);
      c.circle({state_[dx_], state_[dy_]}, r, colors::kWhite);
    }
    overlay(c);
  }

  virtual void overlay(Canvas& c) {}

  // 's' (fields) writes the field at `savepoints` resolution as <title>.png and its values as
  // <title>.txt (one line per row of the picture, top row first).
  void save(const std::string& base) {
    std::vector<double> values;
    int w = 0, h = 0;
    {
      ModelAccess access;
      compute(savepoints(), &values, &w, &h);
    }
    double lo, hi;
    const Image img = colour_map(values, w, h, 0, 0, 1, 1, &lo, &hi);
    RasterCanvas canvas(w, h);
    canvas.view(0, 0, 1, 1);
    canvas.image(img);
    canvas.save(base + ".png");
    std::ostringstream os;
    os << std::setprecision(9);
    for (int y = h - 1; y >= 0; --y) {
      for (int x = 0; x < w; ++x) os << (x ? " " : "") << values[static_cast<size_t>(y) * w + x];
      os << '\n';
    }
    write_file_atomically(base + ".txt", os.str());
    log::info(path(), "saved " + std::to_string(w) + "x" + std::to_string(h) + " field to " + base +
                          ".png and " + base + ".txt (values " + text::format_double(lo) + " to " +
                          text::format_double(hi) + ")");
  }

  Vector dims_, min_, max_;
  int dx_ = 0, dy_ = 1;
  VectorSignal* state_signal_ = nullptr;
  Vector state_;
  std::vector<double> values_;
  int width_ = 0, height_ = 0;
  bool computed_ = false;
  Clock::time_point last_;
};

// Z.5-Z.7: every input dimension is gridded, n = 4 ceil(points^(1/d) / 4) points per dimension
// (config facts 6); the non-shown dimensions are collapsed by `projection` (mean, min or max).
class FieldVisualization : public GridVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("field_dims", "Dimensions to visualize", vec2(0, 1)).online());
    config->push_back(
        CRP::Vec("input_min", "vector.observation_min", "Lower input dimension limit", Vector())
            .system());
    config->push_back(
        CRP::Vec("input_max", "vector.observation_max", "Upper input dimension limit", Vector())
            .system());
    config->push_back(CRP::Int("points", "Number of points to evaluate", 4096).min(1));
    config->push_back(
        CRP::Int("savepoints", "Number of points to evaluate when saving to file ('s')", 1048576)
            .min(1));
    request_state(config);
    config->push_back(CRP::Str("projection", "Method of projecting values onto 2d space", "mean")
                          .options({"mean", "min", "max"})
                          .online());
  }

  void configure(Configuration& config) override {
    GridVisualization::configure(config);
    points_ = config.get<int>("points");
    savepoints_ = config.get<int>("savepoints");
    projection_ = config.get<std::string>("projection");
  }

  void reconfigure(const Configuration& config) override {
    std::lock_guard<std::mutex> lock(render_mutex());
    if (config.has("field_dims")) {
      const Vector d = config.get<Vector>("field_dims");
      check_dims(d, min_.size(), path());
      dims_ = d;
      dx_ = static_cast<int>(d[0]);
      dy_ = static_cast<int>(d[1]);
      computed_ = false;
    }
    if (config.has("projection"))
      projection_ = config.get<std::string>("projection"), computed_ = false;
  }

  // Points per dimension for a budget of `points` over d dimensions.
  static int resolution(int points, Eigen::Index d) {
    const double per = std::pow(static_cast<double>(points), 1.0 / static_cast<double>(d));
    return std::max(4, 4 * static_cast<int>(std::ceil(per / 4 - 1e-9)));
  }

 protected:
  virtual double value(const Vector& x) = 0;

  int points() const override { return points_; }
  int savepoints() const override { return savepoints_; }

  void compute(int points, std::vector<double>* values, int* width, int* height) override {
    const Eigen::Index d = min_.size();
    const int n = resolution(points, d);
    *width = *height = n;
    values->assign(static_cast<size_t>(n) * n, 0.0);
    std::vector<double> count(values->size(), 0.0);
    const int mode = projection_ == "min" ? 1 : projection_ == "max" ? 2 : 0;
    if (mode == 1) std::fill(values->begin(), values->end(), kInf);
    if (mode == 2) std::fill(values->begin(), values->end(), -kInf);
    std::vector<int> idx(static_cast<size_t>(d), 0);
    x_.resize(d);
    while (true) {
      for (Eigen::Index k = 0; k < d; ++k)
        x_[k] = min_[k] + (idx[k] + 0.5) / n * (max_[k] - min_[k]);
      const double v = value(x_);
      double& cell = (*values)[static_cast<size_t>(idx[dy_]) * n + idx[dx_]];
      if (mode == 0) cell += v, ++count[static_cast<size_t>(idx[dy_]) * n + idx[dx_]];
      if (mode == 1) cell = std::min(cell, v);
      if (mode == 2) cell = std::max(cell, v);
      Eigen::Index k = 0;
      for (; k < d; ++k) {
        if (++idx[k] < n) break;
        idx[k] = 0;
      }
      if (k == d) break;
    }
    if (mode == 0)
      for (size_t i = 0; i < values->size(); ++i) (*values)[i] /= std::max(1.0, count[i]);
  }

  void key(unsigned char k) override {
    if (k == 's') save("grl" + file_suffix());
  }

  int points_ = 4096, savepoints_ = 1048576;
  std::string projection_ = "mean";
  Vector x_;
};

class MappingFieldVisualization : public FieldVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    FieldVisualization::request(role, config);
    config->push_back(CRP::Obj("mapping", "mapping", "Mapping"));
    config->push_back(CRP::Int("output_dim", "Output dimension to visualize", 0));
  }
  void configure(Configuration& config) override {
    FieldVisualization::configure(config);
    mapping_ = &config.require<Mapping>("mapping");
    output_dim_ = config.get<int>("output_dim");
    attach();
  }

 protected:
  double value(const Vector& x) override {
    mapping_->read(x, &out_);
    return output_dim_ < out_.size() ? out_[output_dim_] : kNaN;
  }

 private:
  Mapping* mapping_ = nullptr;
  int output_dim_ = 0;
  Vector out_;
};

class PolicyValueFieldVisualization : public FieldVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    FieldVisualization::request(role, config);
    config->push_back(CRP::Obj("policy", "mapping/policy/value", "Value based control policy"));
  }
  void configure(Configuration& config) override {
    FieldVisualization::configure(config);
    policy_ = &config.require<ValuePolicy>("policy");
    attach();
  }

 protected:
  double value(const Vector& x) override {
    obs_.v = x;
    return policy_->value(obs_);
  }

 private:
  ValuePolicy* policy_ = nullptr;
  Observation obs_;
};

class ValueFieldVisualization : public FieldVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    FieldVisualization::request(role, config);
    config->push_back(CRP::Int("output_dim", "Output dimension to visualize", 0));
    config->push_back(CRP::Obj("projector", "projector.observation",
                               "Projects inputs onto representation space"));
    config->push_back(
        CRP::Obj("representation", "representation.value/state", "Value representation"));
  }
  void configure(Configuration& config) override {
    FieldVisualization::configure(config);
    output_dim_ = config.get<int>("output_dim");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    attach();
  }

 protected:
  double value(const Vector& x) override {
    projector_->project(x, &p_);
    representation_->read(p_, &out_);
    return output_dim_ < out_.size() ? out_[output_dim_] : kNaN;
  }

 private:
  int output_dim_ = 0;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Projection p_;
  Vector out_;
};

// Z.13: only the two shown dimensions vary (ceil(sqrt(points)) points each); the others are
// fixed at `operating_point`. Optional state and action overlays; 'i' saves the slice.
class SliceVisualization : public GridVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("field_dims", "Dimensions to visualize", vec2(0, 1)).online());
    config->push_back(
        CRP::Vec("input_min", "vector.observation_min", "Lower input dimension limit", Vector())
            .system());
    config->push_back(
        CRP::Vec("input_max", "vector.observation_max", "Upper input dimension limit", Vector())
            .system());
    config->push_back(
        CRP::Vec("operating_point", "Fixed values for non-visualized dimensions", Vector())
            .online());
    config->push_back(CRP::Int("output_dim", "Output dimension to visualize", 0));
    config->push_back(CRP::Int("points", "Number of points to evaluate", 4096).min(1));
    config->push_back(CRP::Double("delay", "Seconds between updates of the slice", 0.5).min(0));
    request_state(config);
    config->push_back(
        CRP::Obj("action", "signal/vector", "Optional current action to overlay").optional());
    config->push_back(CRP::Obj("mapping", "mapping", "Mapping to visualize"));
  }

  void configure(Configuration& config) override {
    GridVisualization::configure(config);
    operating_point_ = config.get<Vector>("operating_point");
    if (operating_point_.size() == 0) operating_point_ = (min_ + max_) / 2;
    if (operating_point_.size() != min_.size())
      throw ConfigError("operating_point must have " + std::to_string(min_.size()) +
                            " entries (as input_min), found " +
                            text::format_vector(operating_point_),
                        path());
    output_dim_ = config.get<int>("output_dim");
    points_ = config.get<int>("points");
    delay_ = config.get<double>("delay");
    action_signal_ = config.object<VectorSignal>("action");
    mapping_ = &config.require<Mapping>("mapping");
    attach();
  }

  void reconfigure(const Configuration& config) override {
    std::lock_guard<std::mutex> lock(render_mutex());
    if (config.has("operating_point")) {
      const Vector p = config.get<Vector>("operating_point");
      if (p.size() == min_.size()) operating_point_ = p, computed_ = false;
    }
    if (config.has("field_dims")) {
      const Vector d = config.get<Vector>("field_dims");
      check_dims(d, min_.size(), path());
      dims_ = d, dx_ = static_cast<int>(d[0]), dy_ = static_cast<int>(d[1]), computed_ = false;
    }
  }

 protected:
  int points() const override { return points_; }
  double delay() const override { return delay_; }

  void update() override {
    if (action_signal_) action_signal_->get(&action_);
    GridVisualization::update();
  }

  void compute(int points, std::vector<double>* values, int* width, int* height) override {
    const int n = std::max(2, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(points)))));
    *width = *height = n;
    values->resize(static_cast<size_t>(n) * n);
    x_ = operating_point_;
    for (int j = 0; j < n; ++j) {
      x_[dy_] = min_[dy_] + (j + 0.5) / n * (max_[dy_] - min_[dy_]);
      for (int i = 0; i < n; ++i) {
        x_[dx_] = min_[dx_] + (i + 0.5) / n * (max_[dx_] - min_[dx_]);
        mapping_->read(x_, &out_);
        (*values)[static_cast<size_t>(j) * n + i] =
            output_dim_ < out_.size() ? out_[output_dim_] : kNaN;
      }
    }
  }

  // The action as a line from the state: horizontal length proportional to its first entry
  // relative to the largest magnitude seen so far.
  void overlay(Canvas& c) override {
    if (action_.size() == 0 || state_.size() <= std::max(dx_, dy_)) return;
    scale_ = std::max(scale_, std::abs(action_[0]));
    if (scale_ == 0) return;
    const double len = 0.15 * (max_[dx_] - min_[dx_]) * action_[0] / scale_;
    c.line({state_[dx_], state_[dy_]}, {state_[dx_] + len, state_[dy_]}, colors::kBlack, 3);
  }

  void key(unsigned char k) override {
    if (k == 'i') save("grl" + file_suffix());
  }

 private:
  Vector operating_point_, action_, x_, out_;
  VectorSignal* action_signal_ = nullptr;
  Mapping* mapping_ = nullptr;
  int output_dim_ = 0, points_ = 4096;
  double delay_ = 0.5, scale_ = 0;
};

// Averages samples (x, y, value) into a points x points texture; empty cells stay NaN (grey).
void splat(const std::vector<Point2>& at, const std::vector<double>& v, int n, double x0, double y0,
           double x1, double y1, std::vector<double>* values) {
  values->assign(static_cast<size_t>(n) * n, 0.0);
  std::vector<int> count(values->size(), 0);
  for (size_t s = 0; s < at.size(); ++s) {
    const int i = static_cast<int>(std::floor((at[s].x - x0) / (x1 - x0) * n));
    const int j = static_cast<int>(std::floor((at[s].y - y0) / (y1 - y0) * n));
    if (i < 0 || j < 0 || i >= n || j >= n || !std::isfinite(v[s])) continue;
    (*values)[static_cast<size_t>(j) * n + i] += v[s];
    ++count[static_cast<size_t>(j) * n + i];
  }
  for (size_t i = 0; i < values->size(); ++i)
    (*values)[i] = count[i] ? (*values)[i] / count[i] : kNaN;
}

// Z.11: the stored samples of a projector/sample store, at their inputs' shown dimensions,
// coloured by their stored output, averaged per texel of a points x points texture.
class SampleVisualization : public GridVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("field_dims", "Dimensions to visualize", vec2(0, 1)));
    config->push_back(CRP::Vec("field_min", "vector.observation_min",
                               "Lower visualization dimension limit", Vector())
                          .system());
    config->push_back(CRP::Vec("field_max", "vector.observation_max",
                               "Upper visualization dimension limit", Vector())
                          .system());
    config->push_back(CRP::Int("output_dim", "Output dimension to visualize", 0));
    config->push_back(CRP::Int("points", "Texture size", 64).min(2));
    config->push_back(
        CRP::Obj("projector", "projector/sample", "Sample projector whose store to visualize"));
  }

  void configure(Configuration& config) override {
    dims_ = config.get<Vector>("field_dims");
    min_ = config.get<Vector>("field_min");
    max_ = config.get<Vector>("field_max");
    if (min_.size() != max_.size() || min_.size() < 2)
      throw ConfigError("field_min and field_max must have the same size (at least 2), found " +
                            text::format_vector(min_) + " and " + text::format_vector(max_),
                        path());
    check_dims(dims_, min_.size(), path());
    dx_ = static_cast<int>(dims_[0]);
    dy_ = static_cast<int>(dims_[1]);
    output_dim_ = config.get<int>("output_dim");
    points_ = config.get<int>("points");
    projector_ = &config.require<SampleProjector>("projector");
    attach();
  }

 protected:
  int points() const override { return points_; }
  void compute(int points, std::vector<double>* values, int* width, int* height) override {
    at_.clear();
    v_.clear();
    for (size_t i = 0; i < projector_->samples(); ++i) {
      const Vector& in = projector_->sample_input(i);
      const Vector& out = projector_->sample_output(i);
      if (in.size() <= std::max(dx_, dy_)) continue;
      at_.push_back({in[dx_], in[dy_]});
      v_.push_back(output_dim_ < out.size() ? out[output_dim_] : kNaN);
    }
    *width = *height = points;
    splat(at_, v_, points, min_[dx_], min_[dy_], max_[dx_], max_[dy_], values);
  }

 private:
  int output_dim_ = 0, points_ = 64;
  const SampleProjector* projector_ = nullptr;
  std::vector<Point2> at_;
  std::vector<double> v_;
};

// Z.12: the representation at points^2 random states of the input box (fresh ones every update),
// averaged per texel of a points x points texture.
class RandomSampleVisualization : public GridVisualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("field_dims", "Dimensions to visualize", vec2(0, 1)));
    config->push_back(
        CRP::Vec("input_min", "vector.observation_min", "Lower input dimension limit", Vector())
            .system());
    config->push_back(
        CRP::Vec("input_max", "vector.observation_max", "Upper input dimension limit", Vector())
            .system());
    config->push_back(CRP::Int("output_dim", "Output dimension to visualize", 0));
    config->push_back(CRP::Int("points", "Texture size", 64).min(2));
    config->push_back(CRP::Obj("projector", "projector.observation",
                               "Projects inputs onto representation space"));
    config->push_back(
        CRP::Obj("representation", "representation.value/state", "Value representation"));
  }

  void configure(Configuration& config) override {
    GridVisualization::configure(config);
    output_dim_ = config.get<int>("output_dim");
    points_ = config.get<int>("points");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    attach();
  }

 protected:
  int points() const override { return points_; }
  void compute(int points, std::vector<double>* values, int* width, int* height) override {
    const size_t count = static_cast<size_t>(points) * points;
    at_.resize(count);
    v_.resize(count);
    x_.resize(min_.size());
    for (size_t s = 0; s < count; ++s) {
      for (Eigen::Index k = 0; k < min_.size(); ++k) x_[k] = rng().uniform(min_[k], max_[k]);
      projector_->project(x_, &p_);
      representation_->read(p_, &out_);
      at_[s] = {x_[dx_], x_[dy_]};
      v_[s] = output_dim_ < out_.size() ? out_[output_dim_] : kNaN;
    }
    *width = *height = points;
    splat(at_, v_, points, min_[dx_], min_[dy_], max_[dx_], max_[dy_], values);
  }

 private:
  int output_dim_ = 0, points_ = 64;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Projection p_;
  Vector x_, out_;
  std::vector<Point2> at_;
  std::vector<double> v_;
};

GRL_REGISTER_TYPE(Detaching<MappingFieldVisualization>, "visualization/field/mapping",
                  "Visualizes a mapping over a field of states", "visualization/field/policy",
                  "visualization/field/policy/action");
GRL_REGISTER_TYPE(Detaching<PolicyValueFieldVisualization>, "visualization/field/policy/value",
                  "Visualizes the value of a policy over a field of states");
GRL_REGISTER_TYPE(Detaching<ValueFieldVisualization>, "visualization/field/value",
                  "Visualizes an approximation over a field of states",
                  "visualization/value_function", "visualization/field/value_function");
GRL_REGISTER_TYPE(Detaching<SliceVisualization>, "visualization/slice",
                  "Visualizes a slice from a mapping");
GRL_REGISTER_TYPE(Detaching<SampleVisualization>, "visualization/sample",
                  "Visualizes a sample-based approximation");
GRL_REGISTER_TYPE(Detaching<RandomSampleVisualization>, "visualization/sample/random",
                  "Visualizes an approximation over randomly sampled states");

}  // namespace
}  // namespace grl
