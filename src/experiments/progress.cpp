#include <mutex>

#include "grl/experiments/experiment.h"

namespace grl {
namespace {
std::mutex g_mutex;
ProgressListener g_listener;
}  // namespace

void set_progress_listener(ProgressListener listener) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_listener = std::move(listener);
}

void publish_progress(const Progress& progress) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_listener) g_listener(progress);
}

}  // namespace grl
