#include "grl/core/pause.h"

#include <condition_variable>
#include <map>
#include <mutex>

namespace grl {
namespace {

struct Gate {
  std::mutex mutex;
  std::condition_variable changed;
  int active = 0;   // threads running a learning loop
  int paused = 0;   // of which parked at a pause point (or running step hooks)
  int readers = 0;  // ModelAccess objects waiting or held
  bool held = false;
};

Gate& gate() {
  static Gate g;
  return g;
}

// Learning scopes of this thread (nested ones count once).
thread_local int scope_depth = 0;

struct Hooks {
  std::mutex mutex;
  std::map<int, std::function<void()>> hooks;
  int next = 0;
};

Hooks& hooks() {
  static Hooks h;
  return h;
}

struct StepHook {
  int64_t every = 1, count = 0;
  std::function<void()> fn;
};

struct StepHooks {
  std::mutex mutex;  // held while hooks run, so removing one waits for its call to finish
  std::map<int, StepHook> hooks;
  int next = 0;
  std::atomic<int> count{0};  // hooks.size(), read without the mutex
};

StepHooks& step_hooks() {
  static StepHooks h;
  return h;
}

// With g.mutex held: this thread parks until no reader waits or reads.
void park_locked(Gate& g, std::unique_lock<std::mutex>& lock) {
  g.changed.wait(lock, [&] { return g.readers == 0; });
}

void run_due_step_hooks() {
  StepHooks& h = step_hooks();
  std::lock_guard<std::mutex> lock(h.mutex);
  for (auto& [id, hook] : h.hooks) {
    if (++hook.count < hook.every) continue;
    hook.count = 0;
    hook.fn();
  }
}

}  // namespace

namespace pause_detail {

std::atomic<int>& requests() {
  static std::atomic<int> r{0};
  return r;
}

void slow_path(bool step) {
  if (scope_depth == 0) return;  // not a learning loop's thread
  Gate& g = gate();
  std::unique_lock<std::mutex> lock(g.mutex);
  if (!step || step_hooks().count.load(std::memory_order_relaxed) == 0) {
    if (g.readers == 0) return;
    ++g.paused;
    g.changed.notify_all();
    park_locked(g, lock);
    --g.paused;
    return;
  }
  // Step hooks run with this thread counted as parked: a hook may read the models (ModelAccess),
  // and readers in other threads may too while it waits for them.
  ++g.paused;
  g.changed.notify_all();
  lock.unlock();
  try {
    run_due_step_hooks();
  } catch (...) {
    lock.lock();
    --g.paused;
    throw;
  }
  lock.lock();
  park_locked(g, lock);
  --g.paused;
}

}  // namespace pause_detail

LearningScope::LearningScope() {
  if (scope_depth++ > 0) return;
  Gate& g = gate();
  std::unique_lock<std::mutex> lock(g.mutex);
  g.changed.wait(lock, [&] { return g.readers == 0; });
  ++g.active;
}

LearningScope::~LearningScope() {
  if (--scope_depth > 0) return;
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

int add_step_hook(int64_t every, std::function<void()> hook) {
  StepHooks& h = step_hooks();
  std::lock_guard<std::mutex> lock(h.mutex);
  const int id = ++h.next;
  h.hooks[id] = StepHook{every < 1 ? 1 : every, 0, std::move(hook)};
  h.count.fetch_add(1, std::memory_order_relaxed);
  pause_detail::requests().fetch_add(1, std::memory_order_relaxed);
  return id;
}

void remove_step_hook(int id) {
  StepHooks& h = step_hooks();
  std::lock_guard<std::mutex> lock(h.mutex);
  if (h.hooks.erase(id) == 0) return;
  h.count.fetch_sub(1, std::memory_order_relaxed);
  pause_detail::requests().fetch_sub(1, std::memory_order_relaxed);
}

ModelAccess::ModelAccess() {
  Gate& g = gate();
  std::unique_lock<std::mutex> lock(g.mutex);
  ++g.readers;
  pause_detail::requests().fetch_add(1, std::memory_order_relaxed);
  g.changed.wait(lock, [&] { return !g.held && g.paused == g.active; });
  g.held = true;
}

ModelAccess::~ModelAccess() {
  Gate& g = gate();
  std::lock_guard<std::mutex> lock(g.mutex);
  g.held = false;
  --g.readers;
  pause_detail::requests().fetch_sub(1, std::memory_order_relaxed);
  g.changed.notify_all();
}

}  // namespace grl
