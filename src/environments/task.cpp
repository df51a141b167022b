#include "grl/core/configurable.h"
#include "grl/environments/environment.h"

namespace grl {

void Task::request(const std::string& role, ConfigurationRequest* config) {
  config->push_back(CRP::Provided("observation_dims", "int.observation_dims", "Number of observation dimensions"));
  config->push_back(CRP::Provided("observation_min", "vector.observation_min", "Lower limit on observations"));
  config->push_back(CRP::Provided("observation_max", "vector.observation_max", "Upper limit on observations"));
  config->push_back(CRP::Provided("action_dims", "int.action_dims", "Number of action dimensions"));
  config->push_back(CRP::Provided("action_min", "vector.action_min", "Lower limit on actions"));
  config->push_back(CRP::Provided("action_max", "vector.action_max", "Upper limit on actions"));
  config->push_back(CRP::Provided("reward_min", "double.reward_min", "Lower limit on immediate reward"));
  config->push_back(CRP::Provided("reward_max", "double.reward_max", "Upper limit on immediate reward"));
}

void Task::provide(Configuration& config, const Vector& observation_min,
                   const Vector& observation_max, const Vector& action_min,
                   const Vector& action_max, double reward_min, double reward_max) {
  config.set("observation_dims", static_cast<int64_t>(observation_min.size()));
  config.set("observation_min", observation_min);
  config.set("observation_max", observation_max);
  config.set("action_dims", static_cast<int64_t>(action_min.size()));
  config.set("action_min", action_min);
  config.set("action_max", action_max);
  config.set("reward_min", reward_min);
  config.set("reward_max", reward_max);
}

}  // namespace grl
