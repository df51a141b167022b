// trigger: fires once the observation has stayed inside [min, max] for `delay`.
#include "grl/misc/trigger.h"

#include "grl/core/text.h"

namespace grl {

void Trigger::request(const std::string& role, ConfigurationRequest* config) {
  config->push_back(CRP::Vec("min", "vector.observation_min", "Minimum of compartment bounding box", Vector()).system());
  config->push_back(CRP::Vec("max", "vector.observation_max", "Maximum of compartment bounding box", Vector()).system());
  config->push_back(CRP::Double("delay", "Settlement delay for which conditions are continuously fullfilled", 0).min(0));
}

void Trigger::configure(Configuration& config) {
  min_ = config.get<Vector>("min");
  max_ = config.get<Vector>("max");
  delay_ = config.get<double>("delay");
  if (min_.size() != max_.size()) {
    throw ConfigError("'min' has " + std::to_string(min_.size()) + " elements but 'max' has " +
                          std::to_string(max_.size()),
                      path());
  }
  clear();
}

void Trigger::reconfigure(const Configuration& config) {
  if (config.get<std::string>("action", "") == "reset") clear();
}

void Trigger::clear() {
  inside_ = false;
  started_ = false;
  inside_since_ = 0;
  last_time_ = 0;
}

bool Trigger::check(double time, const Vector& obs) {
  if (obs.size() != min_.size()) {
    throw ConfigError("the trigger's box has " + std::to_string(min_.size()) + " dimensions but the observation has " +
                          std::to_string(obs.size()),
                      path());
  }
  if (started_ && time < last_time_) inside_ = false;  // a new episode
  started_ = true;
  last_time_ = time;
  const bool in = (obs.array() >= min_.array()).all() && (obs.array() <= max_.array()).all();
  if (!in) {
    inside_ = false;
    return false;
  }
  if (!inside_) {
    inside_ = true;
    inside_since_ = time;
  }
  return time - inside_since_ >= delay_;
}

GRL_REGISTER_TYPE(Trigger, "trigger", "Event trigger");

}  // namespace grl
