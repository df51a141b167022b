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

// A fresh empty directory under the test temp dir, removed at exit of the test process.
std::string temp_dir(const std::string& name);

// Reads a whole file ("" if missing).
std::string read_file(const std::string& path);

}  // namespace grl::testing
