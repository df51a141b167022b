#include "grl/core/component.h"

#include "grl/core/stop.h"

namespace grl {

std::atomic<bool>& stop_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}

std::unique_ptr<Configurable> create_component(const Configurable& owner, const std::string& type,
                                               const std::string& name,
                                               const Configuration& config) {
  const TypeInfo& info = Registry::instance().resolve(type);
  const std::string path = owner.path().empty() ? name : owner.path() + "/" + name;
  Configuration values;
  values.set_path(path);
  for (const ParamSpec& ps : info.request("")) {
    if (ps.provided()) continue;
    if (const Value* v = config.find(ps.name)) {
      values.set(ps.name, *v);
    } else if (ps.is_object() && !ps.optional) {
      throw ConfigError("internal component " + type + " needs parameter '" + ps.name + "'", path);
    } else {
      values.set(ps.name, ps.default_value);
    }
  }
  std::unique_ptr<Configurable> c = info.create();
  c->attach(&info, path, "", owner.seed());
  c->set_tree(owner.tree());
  c->set_configuration(std::move(values));
  c->configure(c->mutable_configuration());
  return c;
}

}  // namespace grl
