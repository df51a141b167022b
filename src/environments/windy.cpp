// Windy gridworld (environment facts, section 7; Sutton & Barto example 6.5): model/windy and
// task/windy/movement.
#include <algorithm>
#include <cmath>

#include "grl/core/component.h"
#include "grl/environments/environment.h"
#include "grl/environments/regulator.h"

namespace grl {
namespace {

constexpr int kWidth = 10, kHeight = 7;
constexpr int kWind[kWidth] = {0, 0, 0, 1, 1, 1, 2, 2, 1, 0};

// State [X, Y, t]; action [a] with 0 = up, 1 = down, 2 = right, 3 = left. The action value is
// truncated toward zero (a value in [k, k+1) acts as k); values outside [0, 4) are clamped to
// the nearest move. The time element is not advanced.
class WindyModel : public Model {
 public:
  double step(const Vector& state, const Vector& action, Vector* next) override {
    require_state_size(state, 3, "windy", path());
    const double av = action[0], t = state[2];
    const int a =
        std::isfinite(av) ? std::clamp(static_cast<int>(std::clamp(av, -1.0, 4.0)), 0, 3) : 0;
    int x = static_cast<int>(state[0]), y = static_cast<int>(state[1]);
    const int wind = kWind[std::clamp(x, 0, kWidth - 1)];
    switch (a) {
      case 0:
        ++y;
        break;
      case 1:
        --y;
        break;
      case 2:
        ++x;
        break;
      default:
        --x;
        break;
    }
    y += wind;
    if (next->size() != 3) next->resize(3);
    (*next)[0] = std::clamp(x, 0, kWidth - 1);
    (*next)[1] = std::clamp(y, 0, kHeight - 1);
    (*next)[2] = t;
    return 1;
  }
};

GRL_REGISTER_TYPE(WindyModel, "model/windy", "Sutton & Barto's windy gridworld model");

class WindyMovementTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    provide(config, make_vector({0, 0}), make_vector({kWidth - 1, kHeight - 1}), make_vector({0}),
            make_vector({3}), -1, -1);
  }

  void start(int test, Vector* state) override {
    state->resize(3);
    *state << 0, 3, 0;
  }

  void observe(const Vector& s, Observation* obs, int* terminal) const override {
    obs->v = s.head(2);
    *terminal = at_goal(s) ? kAbsorbing : kContinue;
    obs->absorbing = *terminal == kAbsorbing;
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    *reward = -1;
  }

  bool invert(const Observation& obs, Vector* state, double time) const override {
    state->resize(3);
    *state << obs.v[0], obs.v[1], time;
    return true;
  }

  static bool at_goal(const Vector& s) {
    return std::fabs(s[0] - 7) < 0.001 && std::fabs(s[1] - 3) < 0.001;
  }
};

GRL_REGISTER_TYPE(WindyMovementTask, "task/windy/movement", "Windy gridworld movement task");

}  // namespace
}  // namespace grl
