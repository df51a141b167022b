// The error types. ConfigError is the one exception type for bad user input: it carries the
// configuration file, the object path and a message saying what was expected and what was found.
#pragma once

#include <stdexcept>
#include <string>

namespace grl {

struct SourceLocation {
  std::string file;  // empty for inline YAML or the command line
  int line = 0;      // 1-based, 0 = unknown
  int column = 0;    // 1-based, 0 = unknown

  bool known() const { return !file.empty() || line > 0; }
  std::string str() const;
};

// Base of every error GRL throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A problem with the configuration (or another user input): names where, what was expected,
// what was found, and, for typos, the closest valid name.
class ConfigError : public Error {
 public:
  explicit ConfigError(std::string message, std::string path = {}, SourceLocation location = {},
                       std::string hint = {});

  const std::string& message() const { return message_; }
  const std::string& path() const { return path_; }
  const SourceLocation& location() const { return location_; }
  const std::string& hint() const { return hint_; }

  // Context is filled in on the way up: the innermost known path and location win.
  ConfigError& with_path(const std::string& path);
  ConfigError& with_location(const SourceLocation& location);
  ConfigError& with_hint(const std::string& hint);

  const char* what() const noexcept override { return formatted_.c_str(); }

 private:
  void format();
  std::string message_, path_, hint_, formatted_;
  SourceLocation location_;
};

// A learned value, state or output became NaN or infinite.
class NumericError : public Error {
 public:
  NumericError(const std::string& path, const std::string& what)
      : Error(path + ": " + what), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Programmer errors: a check that should never fail, with both operands printed.
[[noreturn]] void check_failed(const char* file, int line, const std::string& what);

#define GRL_CHECK(cond, what)                                          \
  do {                                                                 \
    if (!(cond)) ::grl::check_failed(__FILE__, __LINE__, (what));      \
  } while (0)

}  // namespace grl
