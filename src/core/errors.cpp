#include "grl/core/errors.h"

#include <iostream>
#include <sstream>

namespace grl {

std::string SourceLocation::str() const {
  std::ostringstream os;
  os << (file.empty() ? std::string("<inline>") : file);
  if (line > 0) {
    os << ':' << line;
    if (column > 0) os << ':' << column;
  }
  return os.str();
}

ConfigError::ConfigError(std::string message, std::string path, SourceLocation location,
                         std::string hint)
    : Error(message),
      message_(std::move(message)),
      path_(std::move(path)),
      hint_(std::move(hint)),
      location_(std::move(location)) {
  format();
}

ConfigError& ConfigError::with_path(const std::string& path) {
  if (path_.empty()) path_ = path;
  format();
  return *this;
}

ConfigError& ConfigError::with_location(const SourceLocation& location) {
  if (!location_.known()) location_ = location;
  format();
  return *this;
}

ConfigError& ConfigError::with_hint(const std::string& hint) {
  if (hint_.empty()) hint_ = hint;
  format();
  return *this;
}

void ConfigError::format() {
  std::ostringstream os;
  if (location_.known()) os << location_.str() << ": ";
  if (!path_.empty()) os << path_ << ": ";
  os << message_;
  if (!hint_.empty()) os << " (" << hint_ << ")";
  formatted_ = os.str();
}

void check_failed(const char* file, int line, const std::string& what) {
  std::cerr << "grl: internal error at " << file << ":" << line << ": " << what << std::endl;
  std::abort();
}

}  // namespace grl
