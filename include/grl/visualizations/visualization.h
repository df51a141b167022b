// Visualizations (manual appendix Z) and visualizers (appendix AA).
//
// A Visualization draws one aspect of the learning process on a Canvas. It reads the learning
// thread's values only through signals (copied in update()) and evaluates models only while
// holding a ModelAccess (include/grl/core/pause.h), so drawing never races with learning and never
// changes its results. A Visualizer owns the graphics: visualizer/file renders PNG files headless,
// visualizer/glut shows windows. Like the reference, a visualization needs a visualizer to be
// configured before it (config facts 6); every configured visualizer shows every visualization.
#pragma once

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "grl/core/configurable.h"
#include "grl/visualizations/canvas.h"

namespace grl {

class Visualization : public Configurable {
 public:
  ~Visualization() override;

  // Refreshes the visualization's copy of its data and draws it. Called from a visualizer's
  // thread; calls for one visualization are serialised.
  // With `fresh`, evaluated models are re-evaluated now rather than at their next update time
  // (final frames, pictures saved on request).
  void render(Canvas& canvas, bool fresh = false);
  // A key pressed in the visualization's window.
  void press(unsigned char key);
  // Preferred width/height ratio of a window or picture.
  virtual double aspect() const { return 1.0; }
  // A name for windows and files: the object path with '/' replaced by '_'.
  std::string title() const;

 protected:
  // Reads signals (and, under a ModelAccess, models) into the visualization's own buffers.
  virtual void update() {}
  virtual void draw(Canvas& canvas) = 0;
  virtual void key(unsigned char key) {}
  // Makes the visualization visible to the visualizers; the last step of configure(). Throws
  // ConfigError if no visualizer has been configured.
  void attach();
  // Hides the visualization from the visualizers, waiting for a render in progress to finish.
  void detach();
  // Held during render() and press(); online changes (reconfigure) take it too.
  std::mutex& render_mutex() { return mutex_; }
  // Whether the current render() asked for fresh values.
  bool fresh() const { return fresh_; }

 private:
  std::mutex mutex_;
  bool attached_ = false, fresh_ = false;
};

// Registered visualization types are wrapped in this, so they leave the visualizers' view before
// any of their members is destroyed (a visualizer thread may be drawing them):
//   GRL_REGISTER_TYPE(Detaching<PendulumVisualization>, "visualization/pendulum", "...");
template <class V>
class Detaching final : public V {
 public:
  ~Detaching() override { this->detach(); }
};

class Visualizer : public Configurable {
 public:
  Visualizer();
  ~Visualizer() override;
};

// The visualizations the visualizers show.
namespace visualization_hub {
// Calls fn for every attached visualization; they stay alive during the call.
void for_each(const std::function<void(Visualization&)>& fn);
// Calls fn(v) if v is still attached; returns whether it was.
bool with(const Visualization* v, const std::function<void(Visualization&)>& fn);
int visualizers();
}  // namespace visualization_hub

}  // namespace grl
