// mapping/policy/feed_forward (manual K.6): open-loop controls as a function of time; the action
// at time t is controls([t]) (e.g. mapping/timeline).
#include "grl/policies/policy.h"

namespace grl {
namespace {

class FeedForwardPolicy : public Policy {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("controls", "mapping", "Maps time to controls"));
  }

  void configure(Configuration& config) override { controls_ = &config.require<Mapping>("controls"); }

  void act(double time, const Observation& in, Action* out) override {
    time_[0] = time;
    controls_->read(time_, &out->v);
    out->type = ActionType::kGreedy;
  }

 private:
  Mapping* controls_ = nullptr;
  Vector time_ = Vector::Zero(1);
};

GRL_REGISTER_TYPE(FeedForwardPolicy, "mapping/policy/feed_forward", "Feed-forward policy", "policy/feed_forward");

}  // namespace
}  // namespace grl
