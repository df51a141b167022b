#include "support/test_util.h"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace grl::testing {

std::unique_ptr<ConfigTree> build(const std::string& yaml, uint64_t seed, bool lenient) {
  ConfigTree::Options options;
  options.seed = seed;
  options.seed_given = true;
  options.lenient = lenient;
  auto tree = std::make_unique<ConfigTree>(options);
  tree->load_string(yaml, "test.yaml");
  tree->instantiate();
  return tree;
}

std::string build_error(const std::string& yaml) {
  try {
    build(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string source_path(const std::string& relative) { return std::string(GRL_SOURCE_DIR) + "/" + relative; }

std::string binary_path(const std::string& name) { return std::string(GRL_BIN_DIR) + "/" + name; }

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string without_leak_check() { return "ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\" "; }

int run_command(const std::string& command, std::string* output) {
  output->clear();
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return -1;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) output->append(buf.data(), n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string temp_dir(const std::string& name) {
  const std::filesystem::path base = std::filesystem::temp_directory_path() /
                                     ("grl-test-" + std::to_string(::getpid()));
  const std::filesystem::path dir = base / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  static struct Cleanup {
    std::filesystem::path path;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  } cleanup{base};
  return dir.string();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace grl::testing
