// The Configurable base class and the type registry (manual section 7).
//
// Every component derives from Configurable, declares its parameters in a static
// `request(role, config)` and reads them in `configure(config)`. It is registered with one macro in
// its .cpp file:
//
//   GRL_REGISTER_TYPE(SarsaPredictor, "predictor/sarsa",
//                     "SARSA on-policy value function predictor", "predictor/critic/sarsa");
//
// The registry can enumerate types and their declarations without building objects.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "grl/core/configuration.h"
#include "grl/core/rng.h"

namespace grl {

class Configurable;
class ConfigTree;
using RequestFn = void (*)(const std::string& role, ConfigurationRequest* config);
using FactoryFn = std::function<std::unique_ptr<Configurable>()>;

struct TypeInfo {
  std::string name;
  std::string description;
  std::vector<std::string> aliases;
  FactoryFn create;
  RequestFn request_fn = nullptr;

  // The declared parameters for a given role ("" when instantiated from YAML without one).
  ConfigurationRequest request(const std::string& role = "") const;
  // True if this type may be used where `base` is requested (plain prefix test, as the manual).
  bool is_a(const std::string& base) const;
};

class Registry {
 public:
  static Registry& instance();

  void add(TypeInfo info);
  // Exact name or alias; nullptr if unknown.
  const TypeInfo* find(const std::string& name) const;
  // Resolves exact names, aliases and unique suffixes ("policy/random"); throws ConfigError for
  // unknown (with a did-you-mean hint) or ambiguous names (listing the candidates). With `base`
  // (the kind a parameter requests, e.g. "random_generator"), suffixes are first matched against
  // the types of that kind only, so `uniform` is random_generator/uniform where a generator is
  // expected; the caller still checks that the result is of the kind.
  const TypeInfo& resolve(const std::string& name, const std::string& base = "") const;
  // Canonical types in name order.
  std::vector<const TypeInfo*> types() const;
  std::vector<const TypeInfo*> types_with_prefix(const std::string& prefix) const;
  // Every accepted spelling: canonical names and aliases.
  std::vector<std::string> all_names() const;

 private:
  std::map<std::string, TypeInfo> types_;
  std::map<std::string, std::string> aliases_;  // alias -> canonical
};

struct Registration {
  Registration(const char* name, const char* description, std::vector<std::string> aliases,
               FactoryFn factory, RequestFn request);
};

#define GRL_CONCAT_INNER(a, b) a##b
#define GRL_CONCAT(a, b) GRL_CONCAT_INNER(a, b)
// Registers Class under `name` with a one-line description and optional alias names.
#define GRL_REGISTER_TYPE(Class, name, description, ...)                                   \
  static const ::grl::Registration GRL_CONCAT(grl_registration_, __LINE__)(              \
      name, description, std::vector<std::string>{__VA_ARGS__},                          \
      [] { return std::unique_ptr<::grl::Configurable>(std::make_unique<Class>()); },      \
      &Class::request)

class Configurable {
 public:
  Configurable() = default;
  Configurable(const Configurable&) = delete;
  Configurable& operator=(const Configurable&) = delete;
  virtual ~Configurable() = default;

  // Declares parameters (manual 7.1.1). Subclasses hide this with their own static function,
  // usually calling their base's first.
  static void request(const std::string& role, ConfigurationRequest* config) {}

  // Called once, after every parameter (including other objects) has been resolved. Reads values
  // with config.get<T>(name) / config.object<T>(name); sets provided values with config.set.
  virtual void configure(Configuration& config) {}

  // Online parameter changes and messages (manual 7.1.3). Messages carry an "action" key:
  //   reset {run: r}  - start a new run: clear memories, re-initialise (random streams are
  //                     re-seeded by walk before this is called);
  //   save/load {file: prefix} - write/read memories to prefix + file_suffix().
  // Without "action", `config` holds new values of online parameters (already validated and
  // stored in configuration()).
  virtual void reconfigure(const Configuration& config) {}

  // Sends `message` to every object of this object's subtree, children first, then itself,
  // following references; each object receives it once.
  void walk(const Configuration& message);
  // walk({action: reset, run: run}).
  void reset(int64_t run = 0);

  // Location in the object hierarchy, e.g. "experiment/agent/predictor".
  const std::string& path() const { return path_; }
  // "_experiment_agent_predictor": used to name save files.
  std::string file_suffix() const;
  const TypeInfo& type() const;
  const std::string& type_name() const;

  // The values the object was configured with (and online changes since).
  const Configuration& configuration() const { return config_; }
  // The declaration of this object's parameters, with defaults replaced by current values
  // (manual: "request may also be called while running, returning current values").
  ConfigurationRequest current_request() const;

  // This object's random stream.
  Rng& rng() { return rng_; }
  uint64_t seed() const { return seed_; }
  int64_t run() const { return run_; }

  // Used by the configuration tree when it builds the object.
  void attach(const TypeInfo* type, std::string path, std::string role, uint64_t seed);
  void set_configuration(Configuration config) { config_ = std::move(config); }
  // The configuration tree that built this object (nullptr for objects built by hand).
  const ConfigTree* tree() const { return tree_; }
  void set_tree(const ConfigTree* tree) { tree_ = tree; }
  Configuration& mutable_configuration() { return config_; }
  const std::string& role() const { return role_; }

 protected:
  // Derived classes that own sub-objects created outside the configuration tree report them
  // here (appending to `out`) so walk reaches them too.
  virtual void children(std::vector<Configurable*>* out) const {}

 private:
  // `pending` is one stack shared by the whole walk: each object appends its children, visits
  // them, and truncates it again, so a walk allocates nothing once the buffers have grown.
  void walk_impl(const Configuration& message, std::vector<const Configurable*>* visited,
                 std::vector<Configurable*>* pending);
  void receive(const Configuration& message);

  const TypeInfo* type_ = nullptr;
  const ConfigTree* tree_ = nullptr;
  std::string path_, role_;
  Configuration config_;
  uint64_t seed_ = 0;
  int64_t run_ = 0;
  Rng rng_;
};

}  // namespace grl
