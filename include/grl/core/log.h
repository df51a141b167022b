// Minimal leveled logging to stderr. Levels follow the manual's deployer: 0 error, 1 warning,
// 2 notice, 3 info (default), 4 debug, 5 trace.
#pragma once

#include <sstream>
#include <string>

namespace grl::log {

enum Level { kError = 0, kWarning = 1, kNotice = 2, kInfo = 3, kDebug = 4, kTrace = 5 };

void set_level(int level);
int level();
bool enabled(int level);
void write(int level, const std::string& path, const std::string& message);

inline void error(const std::string& path, const std::string& m) { write(kError, path, m); }
inline void warning(const std::string& path, const std::string& m) { write(kWarning, path, m); }
inline void notice(const std::string& path, const std::string& m) { write(kNotice, path, m); }
inline void info(const std::string& path, const std::string& m) { write(kInfo, path, m); }
inline void debug(const std::string& path, const std::string& m) { write(kDebug, path, m); }

}  // namespace grl::log
