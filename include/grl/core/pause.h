// Pause points: how another thread (a visualizer) reads models that a learning thread updates.
//
// Mappings, policies and representations keep scratch buffers and are not safe to evaluate while
// the learning thread uses them. Learning loops therefore call pause_point() once per step (one
// relaxed atomic load when nobody is waiting); a reader constructs a ModelAccess, which returns
// once every running learning loop is parked at its pause point, and releases them when destroyed.
// With no learning loop running a ModelAccess is granted at once (and a loop that starts waits).
#pragma once

#include <atomic>
#include <functional>

namespace grl {

namespace pause_detail {
std::atomic<int>& requests();
void park();
}  // namespace pause_detail

// Called by a learning thread between steps.
inline void pause_point() {
  if (pause_detail::requests().load(std::memory_order_relaxed) != 0) pause_detail::park();
}

// Marks a learning loop as running for its lifetime (experiments hold one during run()).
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

}  // namespace grl
