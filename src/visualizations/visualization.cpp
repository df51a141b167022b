#include "grl/visualizations/visualization.h"

#include <algorithm>

#include "grl/core/errors.h"

namespace grl {
namespace {

struct Hub {
  std::mutex mutex;
  std::vector<Visualization*> list;
  int visualizers = 0;
};

Hub& hub() {
  static Hub h;
  return h;
}

}  // namespace

Visualization::~Visualization() { detach(); }

void Visualization::detach() {
  if (!attached_) return;
  Hub& h = hub();
  std::lock_guard<std::mutex> lock(h.mutex);
  h.list.erase(std::remove(h.list.begin(), h.list.end(), this), h.list.end());
  attached_ = false;
}

void Visualization::attach() {
  Hub& h = hub();
  std::lock_guard<std::mutex> lock(h.mutex);
  if (h.visualizers == 0) {
    throw ConfigError(type_name() +
                          " requires a configured visualizer to run (define e.g. "
                          "'visualizer: {type: visualizer/file}' before it)",
                      path());
  }
  if (!attached_) h.list.push_back(this);
  attached_ = true;
}

void Visualization::render(Canvas& canvas, bool fresh) {
  std::lock_guard<std::mutex> lock(mutex_);
  fresh_ = fresh;
  update();
  draw(canvas);
}

void Visualization::press(unsigned char key) {
  std::lock_guard<std::mutex> lock(mutex_);
  this->key(key);
}

std::string Visualization::title() const {
  std::string t = path();
  std::replace(t.begin(), t.end(), '/', '_');
  return t.empty() ? "visualization" : t;
}

Visualizer::Visualizer() {
  std::lock_guard<std::mutex> lock(hub().mutex);
  ++hub().visualizers;
}

Visualizer::~Visualizer() {
  std::lock_guard<std::mutex> lock(hub().mutex);
  --hub().visualizers;
}

namespace visualization_hub {

void for_each(const std::function<void(Visualization&)>& fn) {
  Hub& h = hub();
  std::lock_guard<std::mutex> lock(h.mutex);
  for (Visualization* v : h.list) fn(*v);
}

bool with(const Visualization* v, const std::function<void(Visualization&)>& fn) {
  Hub& h = hub();
  std::lock_guard<std::mutex> lock(h.mutex);
  auto it = std::find(h.list.begin(), h.list.end(), v);
  if (it == h.list.end()) return false;
  fn(**it);
  return true;
}

int visualizers() {
  std::lock_guard<std::mutex> lock(hub().mutex);
  return hub().visualizers;
}

}  // namespace visualization_hub

}  // namespace grl
