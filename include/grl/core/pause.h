// Pause points: how another thread (a visualizer) reads models that a learning thread updates.
//
// Mappings, policies and representations keep scratch buffers and are not safe to evaluate while
// the learning thread uses them. Learning loops therefore call pause_point() where a step ends
// (one relaxed atomic load when nobody is waiting), and inner_pause_point() between the parts of
// a long computation inside one step (solver sweeps, planning steps); a reader constructs a
// ModelAccess, which returns once every running learning loop is parked at a pause point, and
// releases them when destroyed. With no learning loop running a ModelAccess is granted at once
// (and a loop that starts waits). Pause points reached in a thread that holds no LearningScope
// (background threads of agents) do nothing.
//
// Step hooks (add_step_hook) run in the learning thread at every N-th pause_point() - the
// reproducible way to render: the same run passes the same pause points in the same order. While
// they run, the thread counts as parked, so a hook may take a ModelAccess.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

namespace grl {

namespace pause_detail {
// Non-zero while a reader waits for (or holds) the models or a step hook is registered.
std::atomic<int>& requests();
void slow_path(bool step);
}  // namespace pause_detail

// Called by a learning thread where a step ends (counted by step hooks).
inline void pause_point() {
  if (pause_detail::requests().load(std::memory_order_relaxed) != 0) pause_detail::slow_path(true);
}

// Called inside one step, between the parts of a long computation whose models are consistent
// there (a value-iteration backup, a planning step); not counted as a step.
inline void inner_pause_point() {
  if (pause_detail::requests().load(std::memory_order_relaxed) != 0) pause_detail::slow_path(false);
}

// Marks a learning loop as running in this thread for its lifetime (experiments hold one during
// run()). Nested scopes in one thread count as one loop.
class LearningScope {
 public:
  LearningScope();
  ~LearningScope();
  LearningScope(const LearningScope&) = delete;
  LearningScope& operator=(const LearningScope&) = delete;
};

// Exclusive read access to the models for its lifetime (one holder at a time).
class ModelAccess {
 public:
  ModelAccess();
  ~ModelAccess();
  ModelAccess(const ModelAccess&) = delete;
  ModelAccess& operator=(const ModelAccess&) = delete;
};

// Called (in the finishing thread, every model still alive) when a learning loop ends, so file
// visualizers can write a last frame. Returns an id for remove_learning_end_hook.
int add_learning_end_hook(std::function<void()> hook);
void remove_learning_end_hook(int id);

// Calls `hook` in the learning thread at every `every`-th pause_point() (counted from now, over
// all learning loops) - after `every` steps, 2 * `every` steps, ... Returns an id for
// remove_step_hook, which waits for a call in progress to finish.
int add_step_hook(int64_t every, std::function<void()> hook);
void remove_step_hook(int id);

}  // namespace grl
