// Test-only component types for the configuration tests (registered in config_objects_test.cpp).
//
// testing/probe requests one parameter of every kind, including a list of objects (the manual's
// `[agent/sub]` style) and a system vector, and records the messages walk() delivers.
// testing/provider publishes a vector under the role `vector.action_min`, so tests can make the
// system-parameter lookup unique or ambiguous at will.
#pragma once

#include <string>
#include <vector>

#include "grl/core/configurable.h"
#include "grl/misc/random_generator.h"

namespace grl::testing {

class Probe : public Configurable {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("count", "A small integer", 1).range(0, 10));
    config->push_back(CRP::Double("ratio", "A fraction", 0.5).range(0, 1).online());
    config->push_back(CRP::Double("offset", "Any number", 0.0).range(-kInf, kInf));
    config->push_back(CRP::Vec("values", "Any vector", Vector()));
    config->push_back(
        CRP::Str("mode", "A string restricted to options", "fast").options({"fast", "slow"}));
    config->push_back(CRP::Str("label", "Any string", ""));
    config->push_back(CRP::Obj("generator", "random_generator", "A random generator").optional());
    config->push_back(CRP::List("parts", "testing/probe", "Sub-probes").optional());
    config->push_back(
        CRP::Obj("grid", "discretizer.observation", "Requested with the role 'observation'")
            .optional());
    config->push_back(
        CRP::Vec("limits", "vector.action_min", "Filled from the provided action_min", Vector())
            .system());
    config->push_back(
        CRP::Provided("total", "int.probe_total", "count plus the totals of the parts"));
  }

  void configure(Configuration& config) override {
    count = config.get<int>("count");
    ratio = config.get<double>("ratio");
    offset = config.get<double>("offset");
    values = config.get<Vector>("values");
    mode = config.get<std::string>("mode");
    label = config.get<std::string>("label");
    generator = config.object<RandomGenerator>("generator");
    parts = config.objects<Probe>("parts");
    limits = config.get<Vector>("limits");
    int64_t total = count;
    for (Probe* p : parts) total += p->configuration().get<int64_t>("total");
    config.set("total", total);
  }

  void reconfigure(const Configuration& config) override {
    messages.push_back(config.get<std::string>("action", "change"));
    delivery_order().push_back(path());
    if (config.has("ratio")) ratio = config.get<double>("ratio");
  }

  // Paths of the probes that received a message, in delivery order (all probes).
  static std::vector<std::string>& delivery_order() {
    static std::vector<std::string> order;
    return order;
  }

  int count = 0;
  double ratio = 0, offset = 0;
  Vector values, limits;
  std::string mode, label;
  RandomGenerator* generator = nullptr;
  std::vector<Probe*> parts;
  std::vector<std::string> messages;
};

class Provider : public Configurable {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("min", "Value to publish", Vector::Constant(1, -1)));
    config->push_back(CRP::Provided("action_min", "vector.action_min", "The published value"));
  }
  void configure(Configuration& config) override {
    config.set("action_min", config.get<Vector>("min"));
  }
};

}  // namespace grl::testing
