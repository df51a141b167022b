#include "grl/core/log.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <mutex>

namespace grl::log {
namespace {
std::atomic<int> g_level{kInfo};
std::mutex g_mutex;
const char* const kNames[] = {"error", "warning", "notice", "info", "debug", "trace"};
const char* const kColours[] = {"\033[31;1m", "\033[33;1m", "\033[36m", "", "\033[2m", "\033[2m"};
}  // namespace

void set_level(int level) { g_level = level; }
int level() { return g_level; }
bool enabled(int level) { return level <= g_level; }

void write(int level, const std::string& path, const std::string& message) {
  if (!enabled(level)) return;
  if (level < 0) level = 0;
  if (level > kTrace) level = kTrace;
  static const bool colour = isatty(STDERR_FILENO);
  std::lock_guard<std::mutex> lock(g_mutex);
  std::string line;
  if (colour && kColours[level][0]) line += kColours[level];
  line += "grl: ";
  line += kNames[level];
  line += ": ";
  if (!path.empty()) line += path + ": ";
  line += message;
  if (colour && kColours[level][0]) line += "\033[0m";
  line += '\n';
  std::fputs(line.c_str(), stderr);
}

}  // namespace grl::log
