// visualizer/file: renders every visualization to PNG files without a display (servers, tests),
// in its own thread every `interval` seconds, in the learning thread every `steps` steps (at the
// learning loop's pause points: reproducible), and once more whenever a learning loop ends.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "grl/core/log.h"
#include "grl/core/pause.h"
#include "grl/visualizations/visualization.h"

namespace grl {
namespace {

class FileVisualizer : public Visualizer {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Str(
        "output", "Directory of the pictures (<title>.png per visualization)", "visualizations"));
    config->push_back(
        CRP::Double("interval",
                    "Seconds between pictures drawn in the visualizer's thread (0 = none)", 1.0)
            .min(0));
    config->push_back(
        CRP::Int("steps",
                 "Steps between pictures drawn in the learning thread at its pause points "
                 "(reproducible; 0 = none)",
                 0)
            .min(0));
    config->push_back(
        CRP::Int("height",
                 "Picture height in pixels (the width follows the visualization's aspect)", 400)
            .range(16, 8192));
    config->push_back(
        CRP::Int("frames",
                 "Number the pictures (<title>-000001.png, ...) instead of overwriting one", 0)
            .range(0, 1));
  }

  void configure(Configuration& config) override {
    output_ = config.get<std::string>("output");
    interval_ = config.get<double>("interval");
    steps_ = config.get<int64_t>("steps");
    height_ = config.get<int>("height");
    frames_ = config.get<int>("frames") != 0;
    // The directory is made with the first picture, so that loading a configuration (grld
    // --dry-run, the configurator's validation) leaves no trace.
    std::error_code ec;
    if (!output_.empty() && std::filesystem::exists(output_, ec) &&
        !std::filesystem::is_directory(output_, ec))
      throw ConfigError("output '" + output_ + "' exists and is not a directory", path());
    hook_ = add_learning_end_hook([this] { render_all(true); });
    if (steps_ > 0) step_hook_ = add_step_hook(steps_, [this] { render_all(true); });
    if (interval_ > 0) thread_ = std::thread([this] { loop(); });
  }

  ~FileVisualizer() override {
    if (step_hook_) remove_step_hook(step_hook_);
    if (hook_) remove_learning_end_hook(hook_);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (
        !wake_.wait_for(lock, std::chrono::duration<double>(interval_), [this] { return stop_; })) {
      lock.unlock();
      render_all(false);
      lock.lock();
    }
  }

  void render_all(bool fresh) {
    std::lock_guard<std::mutex> lock(render_);
    if (!made_directory_ && !output_.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(output_, ec);
      if (ec) {
        log::warning(path(), "cannot create output directory '" + output_ + "': " + ec.message());
        return;
      }
      made_directory_ = true;
    }
    ++frame_;
    visualization_hub::for_each([&](Visualization& v) {
      try {
        const int width = std::max(16, static_cast<int>(std::lround(height_ * v.aspect())));
        RasterCanvas canvas(width, height_);
        v.render(canvas, fresh);
        std::string name = v.title();
        if (frames_) {
          char number[16];
          std::snprintf(number, sizeof(number), "-%06d", frame_);
          name += number;
        }
        canvas.save((std::filesystem::path(output_) / (name + ".png")).string());
      } catch (const std::exception& e) {
        log::warning(path(), std::string("cannot render ") + v.path() + ": " + e.what());
      }
    });
  }

  std::string output_;
  double interval_ = 1;
  int64_t steps_ = 0;
  int height_ = 400, frame_ = 0, hook_ = 0, step_hook_ = 0;
  bool frames_ = false, stop_ = false, made_directory_ = false;
  std::mutex mutex_, render_;
  std::condition_variable wake_;
  std::thread thread_;
};

GRL_REGISTER_TYPE(FileVisualizer, "visualizer/file",
                  "Visualizer writing PNG pictures of every visualization, on a clock or every "
                  "N steps");

}  // namespace
}  // namespace grl
