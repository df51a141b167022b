#include "grl/core/configuration.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include "grl/core/configurable.h"
#include "grl/core/text.h"

namespace grl {

const char* kind_name(ParamKind kind) {
  switch (kind) {
    case ParamKind::kInt: return "int";
    case ParamKind::kDouble: return "double";
    case ParamKind::kVector: return "vector";
    case ParamKind::kString: return "string";
    case ParamKind::kObject: return "object";
    case ParamKind::kObjectList: return "object list";
  }
  return "?";
}

const char* mutability_name(Mutability m) {
  switch (m) {
    case Mutability::kConfiguration: return "configuration";
    case Mutability::kOnline: return "online";
    case Mutability::kSystem: return "system";
    case Mutability::kProvided: return "provided";
  }
  return "?";
}

std::string ParamSpec::type_string() const {
  std::string s = base;
  if (!role.empty()) s += "." + role;
  if (kind == ParamKind::kObjectList) s = "[" + s + "]";
  return s;
}

std::string ParamSpec::default_string() const {
  if (is_object() || provided()) return "";
  return value_to_string(default_value);
}

std::string value_to_string(const Value& v) {
  struct Visitor {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return text::format_double(d); }
    std::string operator()(const Vector& x) const { return text::format_vector(x); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(Configurable* c) const { return c ? c->path() : "none"; }
    std::string operator()(const ObjectList& l) const {
      std::vector<std::string> parts;
      for (Configurable* c : l) parts.push_back(c ? c->path() : "none");
      std::string out = "[";  // appended, not `"[" + ...`: GCC 12 warns falsely on that
      out += text::join(parts, ", ");
      out += ']';
      return out;
    }
  };
  return std::visit(Visitor{}, v);
}

// --- CRP -------------------------------------------------------------------------------------

namespace {
// Splits "int.observation_dims" into ("int", "observation_dims"); "[agent/sub]" into "agent/sub".
void split_type(const std::string& type, std::string* base, std::string* role) {
  std::string t = type;
  if (!t.empty() && t.front() == '[' && t.back() == ']') t = t.substr(1, t.size() - 2);
  const size_t dot = t.find('.');
  if (dot == std::string::npos) {
    *base = t;
    role->clear();
  } else {
    *base = t.substr(0, dot);
    *role = t.substr(dot + 1);
  }
}
}  // namespace

CRP::CRP(std::string name, ParamKind kind, const std::string& type, std::string desc, Value value) {
  spec_.name = std::move(name);
  spec_.kind = kind;
  split_type(type, &spec_.base, &spec_.role);
  spec_.description = std::move(desc);
  spec_.default_value = std::move(value);
  if (kind == ParamKind::kInt) {
    spec_.min = 0;
    spec_.max = INT_MAX;
  }
  if (kind == ParamKind::kObject || kind == ParamKind::kObjectList) spec_.optional = false;
}

CRP CRP::Int(std::string name, std::string desc, int64_t value) {
  return CRP(std::move(name), ParamKind::kInt, "int", std::move(desc), value);
}
CRP CRP::Int(std::string name, std::string type, std::string desc, int64_t value) {
  return CRP(std::move(name), ParamKind::kInt, type, std::move(desc), value);
}
CRP CRP::Double(std::string name, std::string desc, double value) {
  return CRP(std::move(name), ParamKind::kDouble, "double", std::move(desc), value);
}
CRP CRP::Double(std::string name, std::string type, std::string desc, double value) {
  return CRP(std::move(name), ParamKind::kDouble, type, std::move(desc), value);
}
CRP CRP::Vec(std::string name, std::string desc, Vector value) {
  return CRP(std::move(name), ParamKind::kVector, "vector", std::move(desc), std::move(value));
}
CRP CRP::Vec(std::string name, std::string type, std::string desc, Vector value) {
  return CRP(std::move(name), ParamKind::kVector, type, std::move(desc), std::move(value));
}
CRP CRP::Str(std::string name, std::string desc, std::string value) {
  return CRP(std::move(name), ParamKind::kString, "string", std::move(desc), std::move(value));
}
CRP CRP::Str(std::string name, std::string type, std::string desc, std::string value) {
  return CRP(std::move(name), ParamKind::kString, type, std::move(desc), std::move(value));
}
CRP CRP::Obj(std::string name, std::string type, std::string desc) {
  return CRP(std::move(name), ParamKind::kObject, type, std::move(desc), std::monostate());
}
CRP CRP::List(std::string name, std::string type, std::string desc) {
  return CRP(std::move(name), ParamKind::kObjectList, type, std::move(desc), ObjectList());
}
CRP CRP::Provided(std::string name, std::string type, std::string desc) {
  std::string base, role;
  split_type(type, &base, &role);
  ParamKind kind = ParamKind::kObject;
  if (base == "int") kind = ParamKind::kInt;
  else if (base == "double") kind = ParamKind::kDouble;
  else if (base == "vector") kind = ParamKind::kVector;
  else if (base == "string") kind = ParamKind::kString;
  CRP crp(std::move(name), kind, type, std::move(desc), std::monostate());
  crp.spec_.mutability = Mutability::kProvided;
  crp.spec_.min = -kInf;
  crp.spec_.max = kInf;
  return crp;
}

CRP& CRP::range(double min, double max) {
  spec_.min = min;
  spec_.max = max;
  return *this;
}
CRP& CRP::min(double min) {
  spec_.min = min;
  return *this;
}
CRP& CRP::max(double max) {
  spec_.max = max;
  return *this;
}
CRP& CRP::options(std::initializer_list<std::string> options) {
  spec_.options = options;
  return *this;
}
CRP& CRP::options(std::vector<std::string> options) {
  spec_.options = std::move(options);
  return *this;
}
CRP& CRP::optional(bool optional) {
  spec_.optional = optional;
  return *this;
}
CRP& CRP::online() {
  spec_.mutability = Mutability::kOnline;
  return *this;
}
CRP& CRP::system() {
  spec_.mutability = Mutability::kSystem;
  return *this;
}

// --- ConfigurationRequest --------------------------------------------------------------------

void ConfigurationRequest::push_back(const ParamSpec& spec) {
  // A subclass re-declaring a parameter of its base replaces it (e.g. a different default).
  for (ParamSpec& p : params_) {
    if (p.name == spec.name) {
      p = spec;
      return;
    }
  }
  params_.push_back(spec);
}

const ParamSpec* ConfigurationRequest::find(const std::string& name) const {
  for (const ParamSpec& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}

ParamSpec* ConfigurationRequest::find(const std::string& name) {
  for (ParamSpec& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}

void ConfigurationRequest::remove(const std::string& name) {
  params_.erase(std::remove_if(params_.begin(), params_.end(),
                               [&](const ParamSpec& p) { return p.name == name; }),
                params_.end());
}

std::vector<std::string> ConfigurationRequest::names(bool include_provided) const {
  std::vector<std::string> out;
  for (const ParamSpec& p : params_)
    if (include_provided || !p.provided()) out.push_back(p.name);
  return out;
}

// --- Configuration ---------------------------------------------------------------------------

Configuration::Configuration(std::initializer_list<std::pair<std::string, Value>> items) {
  for (const auto& item : items) set(item.first, item.second);
}

void Configuration::set(const std::string& name, Value value) {
  for (auto& item : items_) {
    if (item.first == name) {
      item.second = std::move(value);
      return;
    }
  }
  items_.emplace_back(name, std::move(value));
}

bool Configuration::has(const std::string& name) const { return find(name) != nullptr; }

const Value* Configuration::find(const std::string& name) const {
  for (const auto& item : items_)
    if (item.first == name) return &item.second;
  return nullptr;
}

void Configuration::erase(const std::string& name) {
  items_.erase(std::remove_if(items_.begin(), items_.end(),
                              [&](const auto& item) { return item.first == name; }),
               items_.end());
}

std::string Configuration::str(const std::string& name) const {
  const Value* v = find(name);
  return v ? value_to_string(*v) : "";
}

void Configuration::type_error(const std::string& name, const char* want) const {
  const Value* v = find(name);
  if (v == nullptr) throw ConfigError("parameter '" + name + "' has no value", path_);
  throw ConfigError("parameter '" + name + "' should be " + want + ", found '" +
                        value_to_string(*v) + "'",
                    path_);
}

void Configuration::missing(const std::string& name) const {
  throw ConfigError("required parameter '" + name + "' is not set", path_);
}

void Configuration::kind_mismatch(const std::string& name, Configurable* c,
                                  const char* want) const {
  throw ConfigError("parameter '" + name + "' refers to '" + c->path() + "' of type " +
                        c->type_name() + ", which cannot be used here",
                    path_);
}

Configurable* Configuration::raw_object(const std::string& name) const {
  const Value* v = find(name);
  if (v == nullptr || std::holds_alternative<std::monostate>(*v)) return nullptr;
  if (auto* c = std::get_if<Configurable*>(v)) return *c;
  type_error(name, "an object");
}

ObjectList Configuration::raw_objects(const std::string& name) const {
  const Value* v = find(name);
  if (v == nullptr || std::holds_alternative<std::monostate>(*v)) return {};
  if (auto* l = std::get_if<ObjectList>(v)) return *l;
  if (auto* c = std::get_if<Configurable*>(v)) return {*c};
  type_error(name, "a list of objects");
}

template <>
int64_t Configuration::get<int64_t>(const std::string& name) const {
  const Value* v = find(name);
  if (v != nullptr) {
    if (auto* i = std::get_if<int64_t>(v)) return *i;
    if (auto* d = std::get_if<double>(v)) {
      if (std::isfinite(*d) && *d == std::floor(*d) && std::fabs(*d) < 9.0e18)
        return static_cast<int64_t>(*d);
    }
    if (auto* s = std::get_if<std::string>(v)) {
      double d;
      if (text::parse_double(*s, &d) && std::isfinite(d) && d == std::floor(d) &&
          std::fabs(d) < 9.0e18)
        return static_cast<int64_t>(d);
    }
  }
  type_error(name, "an integer");
}

template <>
int Configuration::get<int>(const std::string& name) const {
  const int64_t i = get<int64_t>(name);
  if (i < INT_MIN || i > INT_MAX) type_error(name, "an integer that fits 32 bits");
  return static_cast<int>(i);
}

template <>
size_t Configuration::get<size_t>(const std::string& name) const {
  const int64_t i = get<int64_t>(name);
  if (i < 0) type_error(name, "a non-negative integer");
  return static_cast<size_t>(i);
}

template <>
unsigned Configuration::get<unsigned>(const std::string& name) const {
  const int64_t i = get<int64_t>(name);
  if (i < 0 || i > UINT_MAX) type_error(name, "a non-negative integer");
  return static_cast<unsigned>(i);
}

template <>
bool Configuration::get<bool>(const std::string& name) const {
  return get<int64_t>(name) != 0;
}

template <>
double Configuration::get<double>(const std::string& name) const {
  const Value* v = find(name);
  if (v != nullptr) {
    if (auto* d = std::get_if<double>(v)) return *d;
    if (auto* i = std::get_if<int64_t>(v)) return static_cast<double>(*i);
    if (auto* x = std::get_if<Vector>(v); x && x->size() == 1) return (*x)[0];
    if (auto* s = std::get_if<std::string>(v)) {
      double d;
      if (text::parse_double(*s, &d)) return d;
    }
  }
  type_error(name, "a number");
}

template <>
Vector Configuration::get<Vector>(const std::string& name) const {
  const Value* v = find(name);
  if (v != nullptr) {
    if (auto* x = std::get_if<Vector>(v)) return *x;
    if (auto* d = std::get_if<double>(v)) return Vector::Constant(1, *d);
    if (auto* i = std::get_if<int64_t>(v)) return Vector::Constant(1, static_cast<double>(*i));
    if (std::holds_alternative<std::monostate>(*v)) return Vector();
  }
  type_error(name, "a vector");
}

template <>
std::string Configuration::get<std::string>(const std::string& name) const {
  const Value* v = find(name);
  if (v != nullptr) {
    if (auto* s = std::get_if<std::string>(v)) return *s;
    if (std::holds_alternative<std::monostate>(*v)) return "";
    if (std::holds_alternative<int64_t>(*v) || std::holds_alternative<double>(*v) ||
        std::holds_alternative<Vector>(*v))
      return value_to_string(*v);
  }
  type_error(name, "a string");
}

}  // namespace grl
