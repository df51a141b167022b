#include "grl/core/pause.h"

#include <condition_variable>
#include <map>
#include <mutex>

namespace grl {
namespace {

struct Gate {
  std::mutex mutex;
  std::condition_variable changed;
  int active = 0;  // running learning loops
  int paused = 0;  // of which parked at a pause point
  bool held = false;
};

Gate& gate() {
  static Gate g;
  return g;
}

struct Hooks {
  std::mutex mutex;
  std::map<int, std::function<void()>> hooks;
  int next = 0;
};

Hooks& hooks() {
  static Hooks h;
  return h;
}

}  // namespace

namespace pause_detail {

std::atomic<int>& requests() {
  static std::atomic<int> r{0};
  return r;
}

void park() {
  Gate& g = gate();
  std::unique_lock<std::mutex> lock(g.mutex);
  ++g.paused;
  g.changed.notify_all();
  g.changed.wait(lock, [] { return requests().load(std::memory_order_relaxed) == 0; });
  --g.paused;
}

}  // namespace pause_detail

LearningScope::LearningScope() {
  Gate& g = gate();
  std::unique_lock<std::mutex> lock(g.mutex);
  g.changed.wait(lock,
                 [] { return pause_detail::requests().load(std::memory_order_relaxed) == 0; });
  ++g.active;
}

LearningScope::~LearningScope() {
  Gate& g = gate();
  {
    std::lock_guard<std::mutex> lock(g.mutex);
    --g.active;
    g.changed.notify_all();
  }
  std::lock_guard<std::mutex> lock(hooks().mutex);
  for (auto& [id, hook] : hooks().hooks) hook();
}

int add_learning_end_hook(std::function<void()> hook) {
  std::lock_guard<std::mutex> lock(hooks().mutex);
  hooks().hooks[++hooks().next] = std::move(hook);
  return hooks().next;
}

void remove_learning_end_hook(int id) {
  std::lock_guard<std::mutex> lock(hooks().mutex);
  hooks().hooks.erase(id);
}

ModelAccess::ModelAccess() {
  Gate& g = gate();
  std::unique_lock<std::mutex> lock(g.mutex);
  pause_detail::requests().fetch_add(1, std::memory_order_relaxed);
  g.changed.wait(lock, [&] { return !g.held && g.paused == g.active; });
  g.held = true;
}

ModelAccess::~ModelAccess() {
  Gate& g = gate();
  std::lock_guard<std::mutex> lock(g.mutex);
  g.held = false;
  pause_detail::requests().fetch_sub(1, std::memory_order_relaxed);
  g.changed.notify_all();
}

}  // namespace grl
