// Helpers for components that create other components themselves (e.g. a provided signal).
#pragma once

#include <memory>
#include <string>

#include "grl/core/configurable.h"

namespace grl {

// Builds a registered component of `type` with default parameters (plus `config` overrides),
// located at `owner.path()/name` and sharing the owner's seed. Throws ConfigError.
std::unique_ptr<Configurable> create_component(const Configurable& owner, const std::string& type,
                                               const std::string& name,
                                               const Configuration& config = {});

template <class T>
std::unique_ptr<T> create_component_as(const Configurable& owner, const std::string& type,
                                       const std::string& name, const Configuration& config = {}) {
  std::unique_ptr<Configurable> c = create_component(owner, type, name, config);
  T* t = dynamic_cast<T*>(c.get());
  GRL_CHECK(t != nullptr, "component " + type + " is not of the requested kind");
  c.release();
  return std::unique_ptr<T>(t);
}

}  // namespace grl
