// Pause points (include/grl/core/pause.h): step hooks run at every N-th step end of a learning
// thread, not at inner pause points nor in threads without a learning scope, and may read the
// models; readers wait for every learning thread, nested scopes counting once.
#include "grl/core/pause.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace grl::testing {
namespace {

TEST(Pause, StepHooksRunAtEveryNthStepOfALearningLoop) {
  std::vector<int> calls;
  int step = 0;
  const int id = add_step_hook(3, [&] { calls.push_back(step); });
  {
    LearningScope scope;
    for (step = 1; step <= 10; ++step) {
      inner_pause_point();  // inside a step: not counted
      pause_point();
      inner_pause_point();
    }
  }
  remove_step_hook(id);
  EXPECT_EQ(calls, (std::vector<int>{3, 6, 9}));
  // Removed: no more calls.
  LearningScope scope;
  for (int i = 0; i < 10; ++i) pause_point();
  EXPECT_EQ(calls.size(), 3u);
}

TEST(Pause, TwoStepHooksCountEachFromItsOwnStart) {
  int a = 0, b = 0;
  LearningScope scope;
  const int ia = add_step_hook(2, [&] { ++a; });
  for (int i = 0; i < 3; ++i) pause_point();
  const int ib = add_step_hook(2, [&] { ++b; });
  for (int i = 0; i < 3; ++i) pause_point();
  remove_step_hook(ia);
  remove_step_hook(ib);
  EXPECT_EQ(a, 3);  // steps 2, 4, 6
  EXPECT_EQ(b, 1);  // its steps 2 (overall 5); its 4th step has not come
}

TEST(Pause, PausePointsOfThreadsWithoutALearningScopeDoNothing) {
  int calls = 0;
  const int id = add_step_hook(1, [&] { ++calls; });
  std::thread background([] {
    for (int i = 0; i < 100; ++i) pause_point();
  });
  background.join();
  for (int i = 0; i < 100; ++i) pause_point();
  remove_step_hook(id);
  EXPECT_EQ(calls, 0);
}

TEST(Pause, AStepHookReadsTheModelsWhileEveryLearningLoopIsParked) {
  // Two learning threads; the hook (in one of them) takes a ModelAccess, which is granted only
  // once the other thread is parked too: while it is held, the other thread's counter stands.
  std::atomic<bool> done{false};
  std::atomic<int> other{0}, accesses{0};
  bool other_moved = false;
  const int id = add_step_hook(1000, [&] {
    ModelAccess access;
    const int before = other.load();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    other_moved = other_moved || other.load() != before;
    ++accesses;
  });
  std::thread second([&] {
    LearningScope scope;
    while (!done) {
      other.fetch_add(1, std::memory_order_relaxed);
      inner_pause_point();
    }
  });
  {
    LearningScope scope;
    while (accesses < 5) pause_point();
  }
  done = true;
  second.join();
  remove_step_hook(id);
  EXPECT_GE(accesses.load(), 5);
  EXPECT_FALSE(other_moved) << "a learning thread ran while a step hook read the models";
}

TEST(Pause, NestedLearningScopesOfAThreadCountOnce) {
  // Counted twice, the reader below would wait forever for a second parked loop.
  std::atomic<bool> done{false};
  std::atomic<int> counter{0};
  std::thread learner([&] {
    LearningScope outer;
    LearningScope inner;
    while (!done) {
      pause_point();
      counter.fetch_add(1, std::memory_order_relaxed);
    }
  });
  while (counter < 100) std::this_thread::yield();
  {
    ModelAccess access;
    const int before = counter;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    EXPECT_EQ(counter, before);
  }
  done = true;
  learner.join();
}

}  // namespace
}  // namespace grl::testing
