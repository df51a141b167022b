// Helpers for building components from YAML in tests.
#pragma once

#include <memory>
#include <string>

#include "grl/core/tree.h"

namespace grl::testing {

// A configuration tree built from YAML text (seed 0 unless given).
std::unique_ptr<ConfigTree> build(const std::string& yaml, uint64_t seed = 0, bool lenient = false);

// The ConfigError message produced by building `yaml` ("" if it builds).
std::string build_error(const std::string& yaml);

// Path of a file in the source tree (e.g. "cfg/pendulum/sarsa_tc.yaml").
std::string source_path(const std::string& relative);
// Path of a built executable (grld, grlq).
std::string binary_path(const std::string& name);

// Runs a shell command; returns its exit status and fills `output` with stdout+stderr.
int run_command(const std::string& command, std::string* output);

// A shell prefix (`ASAN_OPTIONS=...:detect_leaks=0 `) for a child process that loads system
// plugins (Mesa's GL drivers, Open MPI's components) which allocate for the life of the process
// and are unloaded before LeakSanitizer runs, so their leaks can be neither attributed nor
// suppressed. Address and undefined-behaviour checks stay on; harmless in other builds.
std::string without_leak_check();

// A fresh empty directory under the test temp dir, removed at exit of the test process.
std::string temp_dir(const std::string& name);

// True if `part` occurs in `s`.
bool contains(const std::string& s, const std::string& part);

// `s` quoted for the shell (single quotes; a ' inside becomes '\'').
std::string shell_quoted(const std::string& s);

// Reads a whole file ("" if missing).
std::string read_file(const std::string& path);

}  // namespace grl::testing
