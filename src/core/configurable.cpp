#include "grl/core/configurable.h"

#include <algorithm>

#include "grl/core/log.h"
#include "grl/core/text.h"

namespace grl {

// --- TypeInfo / Registry ---------------------------------------------------------------------

ConfigurationRequest TypeInfo::request(const std::string& role) const {
  ConfigurationRequest r;
  if (request_fn) request_fn(role, &r);
  return r;
}

bool TypeInfo::is_a(const std::string& base) const {
  if (base.empty()) return true;
  return text::starts_with(name, base);
}

Registry& Registry::instance() {
  static Registry registry;
  return registry;
}

void Registry::add(TypeInfo info) {
  const std::string name = info.name;
  GRL_CHECK(types_.count(name) == 0, "type '" + name + "' registered twice");
  for (const std::string& alias : info.aliases) {
    GRL_CHECK(aliases_.count(alias) == 0 || aliases_[alias] == name,
              "alias '" + alias + "' registered for two types");
    aliases_[alias] = name;
  }
  types_.emplace(name, std::move(info));
}

const TypeInfo* Registry::find(const std::string& name) const {
  auto it = types_.find(name);
  if (it != types_.end()) return &it->second;
  auto alias = aliases_.find(name);
  if (alias != aliases_.end()) return &types_.at(alias->second);
  return nullptr;
}

namespace {
// The closest type name to a misspelled one, comparing both with whole names and with their last
// segments (so 'sarza' suggests predictor/sarsa); "" if nothing is plausibly meant.
std::string closest_type(const std::string& name, const std::vector<std::string>& names) {
  const size_t segments = static_cast<size_t>(std::count(name.begin(), name.end(), '/')) + 1;
  std::vector<std::string> ends;
  for (const std::string& n : names) {
    size_t pos = n.size();
    for (size_t k = 0; k < segments && pos != std::string::npos; ++k)
      pos = pos == 0 ? std::string::npos : n.rfind('/', pos - 1);
    ends.push_back(pos == std::string::npos ? n : n.substr(pos + 1));
  }
  const std::string whole = text::closest(name, names);
  const std::string end = text::closest(name, ends);
  if (whole.empty() && end.empty()) return "";
  if (end.empty()) return whole;
  const auto at = std::find(ends.begin(), ends.end(), end) - ends.begin();
  const std::string& by_end = names[static_cast<size_t>(at)];
  if (whole.empty()) return by_end;
  return text::edit_distance(name, whole) <= text::edit_distance(name, end) ? whole : by_end;
}

std::string type_hint(const std::string& name, const std::vector<std::string>& names) {
  const std::string c = closest_type(name, names);
  return c.empty() ? "" : "did you mean '" + c + "'?";
}
}  // namespace

const TypeInfo& Registry::resolve(const std::string& name, const std::string& base) const {
  if (const TypeInfo* t = find(name)) return *t;
  if (name.empty()) throw ConfigError("the type is empty; expected a registered type name");
  // Shortened names: a unique suffix, preferring matches at a '/' boundary.
  std::vector<std::string> boundary, plain;
  auto consider = [&](const std::string& spelling, const std::string& canonical) {
    if (!text::ends_with(spelling, name)) return;
    const bool at_boundary =
        spelling.size() == name.size() || spelling[spelling.size() - name.size() - 1] == '/';
    auto& list = at_boundary ? boundary : plain;
    if (std::find(list.begin(), list.end(), canonical) == list.end()) list.push_back(canonical);
  };
  for (const auto& [n, info] : types_) consider(n, n);
  for (const auto& [alias, canonical] : aliases_) consider(alias, canonical);
  std::vector<std::string> matches = boundary.empty() ? plain : boundary;
  if (!base.empty()) {
    std::vector<std::string> of_kind;
    for (const std::string& m : matches)
      if (types_.at(m).is_a(base)) of_kind.push_back(m);
    if (!of_kind.empty()) {
      matches = of_kind;
    } else if (matches.size() > 1) {
      throw ConfigError("type '" + name + "' names " + text::join(matches, ", ") +
                        ", none of them of the expected kind; expected a type starting with '" +
                        base + "' (grlq " + base + " lists them)");
    }
  }
  if (matches.size() == 1) return types_.at(matches.front());
  if (matches.size() > 1) {
    throw ConfigError("type '" + name + "' is ambiguous: it could be " +
                      text::join(matches, ", ") + "; write the full name");
  }
  if (base.empty()) {
    throw ConfigError(
        "unknown type '" + name + "'; expected a registered type name (grlq lists them)", "", {},
        type_hint(name, all_names()));
  }
  // Suggest a type of the expected kind first.
  std::vector<std::string> of_kind;
  for (const std::string& n : all_names())
    if (find(n)->is_a(base)) of_kind.push_back(n);
  std::string hint = type_hint(name, of_kind);
  if (hint.empty()) hint = type_hint(name, all_names());
  throw ConfigError("unknown type '" + name + "'; expected a type starting with '" + base +
                        "' (grlq " + base + " lists them)",
                    "", {}, hint);
}

std::vector<const TypeInfo*> Registry::types() const {
  std::vector<const TypeInfo*> out;
  for (const auto& [n, info] : types_) out.push_back(&info);
  return out;
}

std::vector<const TypeInfo*> Registry::types_with_prefix(const std::string& prefix) const {
  std::vector<const TypeInfo*> out;
  for (const auto& [n, info] : types_)
    if (text::starts_with(n, prefix)) out.push_back(&info);
  return out;
}

std::vector<std::string> Registry::all_names() const {
  std::vector<std::string> out;
  for (const auto& [n, info] : types_) out.push_back(n);
  for (const auto& [alias, canonical] : aliases_) out.push_back(alias);
  return out;
}

Registration::Registration(const char* name, const char* description,
                           std::vector<std::string> aliases, FactoryFn factory,
                           RequestFn request) {
  TypeInfo info;
  info.name = name;
  info.description = description;
  info.aliases = std::move(aliases);
  info.create = std::move(factory);
  info.request_fn = request;
  Registry::instance().add(std::move(info));
}

// --- Configurable ----------------------------------------------------------------------------

void Configurable::attach(const TypeInfo* type, std::string path, std::string role,
                          uint64_t seed) {
  type_ = type;
  path_ = std::move(path);
  role_ = std::move(role);
  seed_ = seed;
  run_ = 0;
  rng_.seed_with(stream_seed(seed_, path_, 0));
  config_.set_path(path_);
}

const TypeInfo& Configurable::type() const {
  static const TypeInfo kUnregistered{"(unregistered)", "", {}, nullptr, nullptr};
  return type_ ? *type_ : kUnregistered;
}

const std::string& Configurable::type_name() const { return type().name; }

std::string Configurable::file_suffix() const {
  std::string s = "_" + path_;
  std::replace(s.begin(), s.end(), '/', '_');
  return s;
}

ConfigurationRequest Configurable::current_request() const {
  ConfigurationRequest r = type().request(role_);
  ConfigurationRequest out;
  for (ParamSpec p : r) {
    if (!p.provided()) {
      if (const Value* v = config_.find(p.name)) p.default_value = *v;
    }
    out.push_back(p);
  }
  return out;
}

void Configurable::walk(const Configuration& message) {
  // Walks run at every episode end (the pause message) and on resets: the buffers are kept per
  // thread and reused; a walk started from inside a walk (a reconfigure that walks a subtree)
  // gets its own.
  thread_local std::vector<const Configurable*> visited_buffer;
  thread_local std::vector<Configurable*> pending_buffer;
  thread_local bool in_use = false;
  if (in_use) {
    std::vector<const Configurable*> visited;
    std::vector<Configurable*> pending;
    walk_impl(message, &visited, &pending);
    return;
  }
  in_use = true;
  visited_buffer.clear();
  pending_buffer.clear();
  try {
    walk_impl(message, &visited_buffer, &pending_buffer);
  } catch (...) {
    in_use = false;
    throw;
  }
  in_use = false;
}

void Configurable::reset(int64_t run) { walk(Configuration{{"action", std::string("reset")}, {"run", run}}); }

void Configurable::walk_impl(const Configuration& message, std::vector<const Configurable*>* visited,
                             std::vector<Configurable*>* pending) {
  if (std::find(visited->begin(), visited->end(), this) != visited->end()) return;
  visited->push_back(this);
  const size_t begin = pending->size();
  for (const auto& [name, value] : config_.entries()) {
    // Provided objects (e.g. a state signal) are owned by this object and reached as children.
    if (auto* c = std::get_if<Configurable*>(&value)) {
      if (*c) pending->push_back(*c);
    } else if (auto* l = std::get_if<ObjectList>(&value)) {
      for (Configurable* x : *l)
        if (x) pending->push_back(x);
    }
  }
  children(pending);
  const size_t end = pending->size();
  // Each child's walk leaves the stack as it found it, so [begin, end) stays in place.
  for (size_t i = begin; i < end; ++i) (*pending)[i]->walk_impl(message, visited, pending);
  pending->resize(begin);
  receive(message);
}

void Configurable::receive(const Configuration& message) {
  const std::string action = message.get<std::string>("action", "");
  if (action == "reset") {
    run_ = message.get<int64_t>("run", 0);
    rng_.seed_with(stream_seed(seed_, path_, static_cast<uint64_t>(run_)));
    reconfigure(message);
    return;
  }
  if (!action.empty()) {
    reconfigure(message);
    return;
  }
  // A parameter change: apply the keys this object declares as online.
  const ConfigurationRequest r = type().request(role_);
  Configuration changed;
  for (const auto& [name, value] : message.entries()) {
    const ParamSpec* spec = r.find(name);
    if (spec == nullptr || spec->mutability != Mutability::kOnline) continue;
    log::info(path_, name + ": " + config_.str(name) + " -> " + value_to_string(value));
    config_.set(name, value);
    changed.set(name, value);
  }
  if (!changed.empty()) reconfigure(changed);
}

}  // namespace grl
