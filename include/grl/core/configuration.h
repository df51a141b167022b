// Parameter declarations (ConfigurationRequest, CRP) and parameter values (Configuration).
//
// A component declares its parameters once, in a static `request(role, config)` function (manual
// 7.1.1). The same declaration drives YAML validation, defaults, the catalogue (grlq), the
// configurator and the bindings. At configure time the component reads its values through typed
// accessors (`config.get<int>("tilings")`); there is never a second default in the code.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <typeinfo>
#include <variant>
#include <vector>

#include "grl/core/errors.h"
#include "grl/core/types.h"

namespace grl {

class Configurable;

using ObjectList = std::vector<Configurable*>;
// A parameter value. monostate = unset / "none" for an optional object.
using Value = std::variant<std::monostate, int64_t, double, Vector, std::string, Configurable*, ObjectList>;

enum class ParamKind { kInt, kDouble, kVector, kString, kObject, kObjectList };

// How a parameter may change (manual 7.1.3 and 7.2).
enum class Mutability {
  kConfiguration,  // set once, at instantiation
  kOnline,         // may be changed while running (reconfigure)
  kSystem,         // normally filled from a value the system provides under the same role
  kProvided,       // an output of the object, published after configure
};

const char* kind_name(ParamKind kind);
const char* mutability_name(Mutability m);

// One configuration request parameter (CRP).
struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::kInt;
  std::string base;  // object kinds: required type prefix ("projector"); scalars: "int", "double"…
  std::string role;  // "observation_dims", "value/action", "pair"; may be a '+'-joined compound
  std::string description;
  Value default_value;
  double min = -kInf, max = kInf;  // numeric kinds
  std::vector<std::string> options;  // strings restricted to a list
  bool optional = true;
  Mutability mutability = Mutability::kConfiguration;

  // "int.observation_dims", "representation.value/action", "[agent/sub]".
  std::string type_string() const;
  std::string default_string() const;  // "" for objects
  bool provided() const { return mutability == Mutability::kProvided; }
  bool numeric() const { return kind == ParamKind::kInt || kind == ParamKind::kDouble; }
  bool is_object() const { return kind == ParamKind::kObject || kind == ParamKind::kObjectList; }
};

// Builder for ParamSpec; the static constructors mirror the manual's CRP(...) forms.
class CRP {
 public:
  // Integers. Default range [0, INT_MAX] (most integers are counts); widen with range().
  static CRP Int(std::string name, std::string desc, int64_t value);
  static CRP Int(std::string name, std::string type, std::string desc, int64_t value);
  static CRP Double(std::string name, std::string desc, double value);
  static CRP Double(std::string name, std::string type, std::string desc, double value);
  static CRP Vec(std::string name, std::string desc, Vector value = Vector());
  static CRP Vec(std::string name, std::string type, std::string desc, Vector value);
  static CRP Str(std::string name, std::string desc, std::string value);
  static CRP Str(std::string name, std::string type, std::string desc, std::string value);
  // Another object whose type starts with `type` ("projector.pair": prefix projector, role pair).
  // Required unless optional() is called.
  static CRP Obj(std::string name, std::string type, std::string desc);
  // A list of objects, each of whose types starts with `type`.
  static CRP List(std::string name, std::string type, std::string desc);
  // A value the object publishes after configure ("int.observation_dims", "signal/vector.state").
  static CRP Provided(std::string name, std::string type, std::string desc);

  CRP& range(double min, double max);
  CRP& min(double min);
  CRP& max(double max);
  CRP& options(std::initializer_list<std::string> options);
  CRP& options(std::vector<std::string> options);
  CRP& optional(bool optional = true);
  CRP& required() { return optional(false); }
  CRP& online();
  CRP& system();

  const ParamSpec& spec() const { return spec_; }
  operator ParamSpec() const { return spec_; }  // NOLINT: builder converts implicitly

 private:
  CRP(std::string name, ParamKind kind, const std::string& type, std::string desc, Value value);
  ParamSpec spec_;
};

// The list of parameters an object requests and provides.
class ConfigurationRequest {
 public:
  void push_back(const ParamSpec& spec);
  const std::vector<ParamSpec>& params() const { return params_; }
  const ParamSpec* find(const std::string& name) const;
  ParamSpec* find(const std::string& name);
  void remove(const std::string& name);  // lets a subclass drop a parameter of its base
  std::vector<std::string> names(bool include_provided = false) const;
  auto begin() const { return params_.begin(); }
  auto end() const { return params_.end(); }
  size_t size() const { return params_.size(); }

 private:
  std::vector<ParamSpec> params_;
};

// Parameter values of one object, in declaration order; also used for run-time messages
// ({action: reset, run: 2}, {action: save, file: out-}) and to publish provided values.
class Configuration {
 public:
  Configuration() = default;
  Configuration(std::initializer_list<std::pair<std::string, Value>> items);

  void set(const std::string& name, Value value);
  bool has(const std::string& name) const;
  const Value* find(const std::string& name) const;
  void erase(const std::string& name);

  // Typed access. T is one of int, int64_t, size_t, unsigned, bool, double, Vector, std::string.
  // A missing or mistyped value is a ConfigError naming the object path and the parameter.
  template <class T>
  T get(const std::string& name) const;
  // Like get, but returns `fallback` when the value is absent (for messages and optional keys).
  template <class T>
  T get(const std::string& name, const T& fallback) const {
    return has(name) ? get<T>(name) : fallback;
  }

  // An object parameter, checked to be of kind T; nullptr for an optional "none".
  template <class T>
  T* object(const std::string& name) const {
    Configurable* c = raw_object(name);
    if (c == nullptr) return nullptr;
    T* t = dynamic_cast<T*>(c);
    if (t == nullptr) kind_mismatch(name, c, typeid(T).name());
    return t;
  }
  // Like object(), but a ConfigError if the object is absent.
  template <class T>
  T& require(const std::string& name) const {
    T* t = object<T>(name);
    if (t == nullptr) missing(name);
    return *t;
  }
  template <class T>
  std::vector<T*> objects(const std::string& name) const {
    std::vector<T*> out;
    for (Configurable* c : raw_objects(name)) {
      T* t = dynamic_cast<T*>(c);
      if (t == nullptr && c != nullptr) kind_mismatch(name, c, typeid(T).name());
      out.push_back(t);
    }
    return out;
  }

  // "alpha=0.2" style rendering of one value, for messages.
  std::string str(const std::string& name) const;

  const std::vector<std::pair<std::string, Value>>& entries() const { return items_; }
  bool empty() const { return items_.empty(); }

  // Path of the object this configuration belongs to (for error messages).
  void set_path(std::string path) { path_ = std::move(path); }
  const std::string& path() const { return path_; }

 private:
  Configurable* raw_object(const std::string& name) const;
  ObjectList raw_objects(const std::string& name) const;
  [[noreturn]] void kind_mismatch(const std::string& name, Configurable* c, const char* want) const;
  [[noreturn]] void missing(const std::string& name) const;
  [[noreturn]] void type_error(const std::string& name, const char* want) const;

  std::vector<std::pair<std::string, Value>> items_;
  std::string path_;
};

// Renders a value as configuration text: 3, 0.2, [1, 2], text, or an object's path.
std::string value_to_string(const Value& v);

template <>
int64_t Configuration::get<int64_t>(const std::string& name) const;
template <>
int Configuration::get<int>(const std::string& name) const;
template <>
size_t Configuration::get<size_t>(const std::string& name) const;
template <>
unsigned Configuration::get<unsigned>(const std::string& name) const;
template <>
bool Configuration::get<bool>(const std::string& name) const;
template <>
double Configuration::get<double>(const std::string& name) const;
template <>
Vector Configuration::get<Vector>(const std::string& name) const;
template <>
std::string Configuration::get<std::string>(const std::string& name) const;

}  // namespace grl
