#include <iomanip>
#include <mutex>
#include <sstream>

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

std::string column_header(const std::vector<std::string>& names, bool comment) {
  std::ostringstream os;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) os << ' ';
    if (i == 0 && comment) {
      os << '#' << std::setw(14) << names[i];
    } else {
      os << std::setw(15) << names[i];
    }
  }
  return os.str();
}

void publish_progress(const Progress& progress) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_listener) g_listener(progress);
}

}  // namespace grl
