// Plots of signals (manual Z.14 and Z.17).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "grl/core/text.h"
#include "grl/signals/signal.h"
#include "grl/visualizations/visualization.h"

namespace grl {
namespace {

const Color kSeries[] = {{0.1, 0.2, 0.85},  {0.85, 0.1, 0.1}, {0.1, 0.6, 0.1},
                         {0.95, 0.55, 0.1}, {0.5, 0.1, 0.7},  {0.1, 0.6, 0.7}};

// Checks input_dims against input_min/input_max: one limit per shown dimension.
void check_limits(const Vector& dims, const Vector& min, const Vector& max,
                  const std::string& path) {
  if (dims.size() == 0) throw ConfigError("input_dims is empty; name at least one dimension", path);
  if (min.size() != dims.size() || max.size() != dims.size())
    throw ConfigError("input_min and input_max need one entry per input_dims entry (" +
                          std::to_string(dims.size()) + "), found " + text::format_vector(min) +
                          " and " + text::format_vector(max),
                      path);
  for (Eigen::Index i = 0; i < dims.size(); ++i)
    if (dims[i] < 0 || dims[i] != std::floor(dims[i]))
      throw ConfigError(
          "input_dims entry " + text::format_double(dims[i]) + " is not a dimension index", path);
}

double normalised(double v, double lo, double hi) { return hi > lo ? (v - lo) / (hi - lo) : 0.5; }

// Z.14: the last `memory` values of input_dims of a signal against time, each scaled to its
// [input_min, input_max]. A sampling thread reads the signal (wait-free) every 10 ms and keeps a
// point whenever it changed, so the plot does not depend on how often a visualizer draws; render()
// also samples.
class StateVisualization : public Visualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("input_dims", "Input dimensions to visualize", Vector::Zero(1)));
    config->push_back(
        CRP::Vec("input_min", "Lower input dimension limit", Vector::Constant(1, -1)));
    config->push_back(CRP::Vec("input_max", "Upper input dimension limit", Vector::Constant(1, 1)));
    config->push_back(CRP::Int("memory", "Number of data points to draw", 256).min(2));
    config->push_back(CRP::Obj("state", "signal/vector", "State to visualize"));
  }

  void configure(Configuration& config) override {
    dims_ = config.get<Vector>("input_dims");
    min_ = config.get<Vector>("input_min");
    max_ = config.get<Vector>("input_max");
    check_limits(dims_, min_, max_, path());
    memory_ = config.get<size_t>("memory");
    signal_ = &config.require<VectorSignal>("state");
    history_.assign(static_cast<size_t>(dims_.size()), std::vector<double>(memory_, kNaN));
    sampler_ = std::thread([this] {
      std::unique_lock<std::mutex> lock(sample_mutex_);
      while (!wake_.wait_for(lock, std::chrono::milliseconds(10), [this] { return stop_; }))
        sample();
    });
    attach();
  }

  ~StateVisualization() override {
    {
      std::lock_guard<std::mutex> lock(sample_mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (sampler_.joinable()) sampler_.join();
  }

 public:
  double aspect() const override { return 2; }

 protected:
  void update() override {
    std::lock_guard<std::mutex> lock(sample_mutex_);
    sample();
    filled_copy_ = filled_;
    next_copy_ = next_;
    copy_ = history_;
  }

  // With sample_mutex_ held.
  void sample() {
    const uint64_t version = signal_->version();
    if (version == version_) return;
    version_ = version;
    signal_->get(&value_);
    for (Eigen::Index i = 0; i < dims_.size(); ++i) {
      const auto d = static_cast<Eigen::Index>(dims_[i]);
      history_[i][next_] = d < value_.size() ? value_[d] : kNaN;
    }
    next_ = (next_ + 1) % memory_;
    filled_ = std::min(filled_ + 1, memory_);
  }

  void draw(Canvas& c) override {
    c.clear(colors::kWhite);
    c.view(-0.02, -0.05, 1.02, 1.05);
    c.frame({0, 0}, {1, 1}, colors::kGrey, 1);
    for (size_t i = 0; i < copy_.size(); ++i) {
      line_.clear();
      for (size_t k = 0; k < filled_copy_; ++k) {
        const size_t at = (next_copy_ + memory_ - filled_copy_ + k) % memory_;
        const double v = copy_[i][at];
        if (!std::isfinite(v)) continue;
        line_.push_back({static_cast<double>(k) / (memory_ - 1),
                         std::clamp(normalised(v, min_[i], max_[i]), 0.0, 1.0)});
      }
      c.polyline(line_, kSeries[i % 6], 2);
    }
  }

 private:
  Vector dims_, min_, max_, value_;
  size_t memory_ = 256, next_ = 0, filled_ = 0, next_copy_ = 0, filled_copy_ = 0;
  uint64_t version_ = 0;
  VectorSignal* signal_ = nullptr;
  std::vector<std::vector<double>> history_, copy_;
  std::mutex sample_mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread sampler_;
  std::vector<Point2> line_;
};

// Z.17: a trajectory (signal/matrix, one row per time step): with two input_dims, the path of
// (column dims[0], column dims[1]) in the [input_min, input_max] box; with one or more than two,
// every column against the row index.
class TrajectoryVisualization : public Visualization {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(
        CRP::Vec("input_dims", "Input dimensions to visualize", Vector::LinSpaced(2, 0, 1)));
    config->push_back(
        CRP::Vec("input_min", "Lower input dimension limit", Vector::Constant(2, -1)));
    config->push_back(CRP::Vec("input_max", "Upper input dimension limit", Vector::Constant(2, 1)));
    config->push_back(CRP::Obj("trajectory", "signal/matrix", "Trajectory to visualize"));
  }

  void configure(Configuration& config) override {
    dims_ = config.get<Vector>("input_dims");
    min_ = config.get<Vector>("input_min");
    max_ = config.get<Vector>("input_max");
    check_limits(dims_, min_, max_, path());
    signal_ = &config.require<MatrixSignal>("trajectory");
    attach();
  }

 protected:
  void update() override {
    const uint64_t version = signal_->version();
    if (version != version_) trajectory_ = signal_->get(), version_ = version;
  }

  void draw(Canvas& c) override {
    c.clear(colors::kWhite);
    c.view(-0.02, -0.02, 1.02, 1.02);
    c.frame({0, 0}, {1, 1}, colors::kGrey, 1);
    const Eigen::Index rows = trajectory_.rows();
    if (rows == 0) return;
    auto column = [&](Eigen::Index i, Eigen::Index r) {
      const auto d = static_cast<Eigen::Index>(dims_[i]);
      return d < trajectory_.cols() ? normalised(trajectory_(r, d), min_[i], max_[i]) : kNaN;
    };
    if (dims_.size() == 2) {
      line_.clear();
      for (Eigen::Index r = 0; r < rows; ++r) line_.push_back({column(0, r), column(1, r)});
      c.polyline(line_, kSeries[0], 2);
      c.circle(line_.front(), 0.015, colors::kGreen);
      c.circle(line_.back(), 0.015, colors::kRed);
      return;
    }
    for (Eigen::Index i = 0; i < dims_.size(); ++i) {
      line_.clear();
      for (Eigen::Index r = 0; r < rows; ++r)
        line_.push_back({rows > 1 ? static_cast<double>(r) / (rows - 1) : 0.5, column(i, r)});
      c.polyline(line_, kSeries[i % 6], 2);
    }
  }

 private:
  Vector dims_, min_, max_;
  MatrixSignal* signal_ = nullptr;
  uint64_t version_ = 0;
  Matrix trajectory_;
  std::vector<Point2> line_;
};

GRL_REGISTER_TYPE(Detaching<StateVisualization>, "visualization/state", "Plots state values");
GRL_REGISTER_TYPE(Detaching<TrajectoryVisualization>, "visualization/trajectory",
                  "Plots trajectories");

}  // namespace
}  // namespace grl
