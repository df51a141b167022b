// The configuration tree: YAML loading, merging, references, expressions, instantiation and
// write-back (manual 7, config facts 1-2).
//
//   ConfigTree tree;
//   tree.load_file("cfg/pendulum/sarsa_tc.yaml");
//   tree.override_value("experiment/agent/predictor/alpha", "0.1");
//   tree.instantiate();
//   auto* experiment = tree.get<Experiment>("experiment");
//
// The tree owns every object it builds; parameters that refer to other objects hold non-owning
// pointers resolved at build time.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "grl/core/configurable.h"

namespace grl {

struct TreeNode;

class ConfigTree {
 public:
  struct Options {
    bool lenient = false;  // unknown keys are warnings instead of errors
    uint64_t seed = 0;     // global seed (a top-level `seed:` key overrides a default of 0)
    bool seed_given = false;  // true if `seed` came from the command line (wins over the file)
    // Absolute references starting with `first` are read as starting with `second` (applied in
    // order); set by relocated().
    std::vector<std::pair<std::string, std::string>> rebase;
  };

  ConfigTree();
  explicit ConfigTree(Options options);
  ~ConfigTree();
  ConfigTree(ConfigTree&&) noexcept;
  ConfigTree& operator=(ConfigTree&&) noexcept;

  // Loads a YAML file and deep-merges it over what is already loaded (later files win key by key).
  void load_file(const std::string& filename);
  // Loads YAML text (e.g. inline YAML from the command line).
  void load_string(const std::string& yaml, const std::string& name = "");
  // Loads an argument the way grld does: an existing file, a `path=value` override, or inline YAML.
  void load_argument(const std::string& argument);
  // Sets `path` (e.g. experiment/agent/predictor/alpha) to a YAML value, creating maps as needed.
  void override_value(const std::string& path, const std::string& yaml_value);

  // Builds every top-level object in document order. Throws ConfigError.
  void instantiate();
  bool instantiated() const { return instantiated_; }

  // After instantiate(): the object at `path`, or nullptr.
  Configurable* find(const std::string& path) const;
  template <class T>
  T* get(const std::string& path) const {
    return dynamic_cast<T*>(find(path));
  }
  // The resolved value at `path` (a parameter, provided value or object), or nullptr.
  const Value* value(const std::string& path) const;
  bool has(const std::string& path) const;

  // The built configuration as YAML: objects with all parameters (defaults included), references
  // as paths, everything else as resolved values; provided values omitted.
  std::string dump() const;
  // The YAML as loaded and merged, before instantiation.
  std::string source() const;

  // A new, uninstantiated tree with this tree's configuration as loaded (values the instantiation
  // added - defaults, system values, provided values - are not copied), in which the object
  // definition at `from` takes the place of the node at `to`; absolute references into `from` are
  // rebased to `to`. Used to build independent copies of a subtree, e.g. experiment/multi moves
  // its prototype "experiment/experiment" to "experiment", so that each copy is the same object
  // tree a configuration with the prototype as its experiment would give.
  std::unique_ptr<ConfigTree> relocated(const std::string& from, const std::string& to,
                                        Options options) const;

  // Effective seed (command line, else top-level `seed:`, else 0).
  uint64_t seed() const { return options_.seed; }
  const Options& options() const { return options_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  // Top-level keys in document order.
  std::vector<std::string> top_level_keys() const;

 private:
  friend struct Instantiator;
  Options options_;
  std::unique_ptr<TreeNode> root_;
  std::vector<std::string> warnings_;
  bool instantiated_ = false;
};

}  // namespace grl
