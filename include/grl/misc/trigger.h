// trigger: an event that fires once an observation has stayed inside a box for a while (e.g. the
// end of a stand-up phase).
#pragma once

#include "grl/core/configurable.h"

namespace grl {

class Trigger : public Configurable {
 public:
  static void request(const std::string& role, ConfigurationRequest* config);
  void configure(Configuration& config) override;
  void reconfigure(const Configuration& config) override;

  // True when `obs` is inside [min, max] and has been continuously since at least `delay` ago
  // (times are those passed to check; a check outside the box, or a time earlier than the last
  // one - a new episode - restarts the count).
  bool check(double time, const Vector& obs);
  void clear();

 private:
  Vector min_, max_;
  double delay_ = 0, inside_since_ = 0, last_time_ = 0;
  bool inside_ = false, started_ = false;
};

}  // namespace grl
