// Environment step cost: every environment through the Environment interface (environment/
// modeled or the model's own stepping, task observation and reward), next to a bare hand-written
// loop of the same equations, integration and reward with fixed-size arrays. The ratio shows
// the overhead of the component design. Results: docs/performance/environments.md.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/environments/puddle_map.h"

namespace grl {
namespace {

// ---- Through the component interface -------------------------------------------------------

void component(benchmark::State& state, const std::string& yaml, const Vector& action) {
  ConfigTree tree;
  tree.load_string(yaml, "bench.yaml");
  tree.instantiate();
  auto* env = tree.get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  double reward = 0;
  int terminal = 0;
  for (auto _ : state) {
    env->step(action, &obs, &reward, &terminal);
    if (terminal) env->start(0, &obs);
    benchmark::DoNotOptimize(reward);
    benchmark::DoNotOptimize(obs.v.data());
  }
}

std::string modeled(const std::string& dynamics, const std::string& task, double step = 0.05,
                    const std::string& extra = "") {
  return "environment:\n  type: environment/modeled\n  model:\n    type: model/dynamical\n"
         "    control_step: " +
         std::to_string(step) +
         "\n    integration_steps: 5\n    dynamics:\n"
         "      type: " +
         dynamics + "\n" + extra + "  task:\n    type: " + task + "\n";
}

Vector vec(std::initializer_list<double> v) {
  Vector out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

// ---- Bare loops ----------------------------------------------------------------------------

template <size_t N, class F>
void rk4(std::array<double, N>* x, double h, F&& f) {
  std::array<double, N> k1, k2, k3, k4, t;
  f(*x, &k1);
  for (size_t i = 0; i < N; ++i) t[i] = (*x)[i] + 0.5 * h * k1[i];
  f(t, &k2);
  for (size_t i = 0; i < N; ++i) t[i] = (*x)[i] + 0.5 * h * k2[i];
  f(t, &k3);
  for (size_t i = 0; i < N; ++i) t[i] = (*x)[i] + h * k3[i];
  f(t, &k4);
  for (size_t i = 0; i < N; ++i) (*x)[i] += h * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) / 6;
}

double upright(double a) {
  a = std::fmod(std::fabs(a), 2 * M_PI);
  return a > M_PI ? a - 2 * M_PI : a;
}

// The action of a bare loop, read from memory every step (as the component receives it) so the
// compiler cannot fold it into the equations.
const double* action(std::initializer_list<double> v) {
  static double storage[8];
  size_t i = 0;
  for (double x : v) storage[i++] = x;
  benchmark::DoNotOptimize(storage);
  return storage;
}

// Runs `step(x) -> done` repeatedly, resetting with `reset(x)`.
template <size_t N, class Step, class Reset>
void bare(benchmark::State& state, Reset&& reset, Step&& step) {
  std::array<double, N> x;
  reset(&x);
  for (auto _ : state) {
    double reward = 0;
    if (step(&x, &reward)) reset(&x);
    benchmark::DoNotOptimize(reward);
    benchmark::DoNotOptimize(x.data());
  }
}

// Cart-pole swing-up.
void cart_pole_deriv(const std::array<double, 5>& s, std::array<double, 5>* d, double f) {
  const double th = s[1], w = s[3], st = std::sin(th), ct = std::cos(th);
  const double temp = (f + 0.05 * w * w * st) / 1.1;
  const double thacc = (9.8 * st - ct * temp) / (0.5 * (4.0 / 3.0 - 0.1 * ct * ct / 1.1));
  double xacc = temp - 0.05 * thacc * ct / 1.1, xd = s[2];
  if (s[0] > 2.4 && xd > 0) {
    xd = 0;
    if (xacc > 0) xacc = 0;
  } else if (s[0] < -2.4 && xd < 0) {
    xd = 0;
    if (xacc < 0) xacc = 0;
  }
  *d = {xd, w, xacc, thacc, 1};
}

void BM_CartPole_Component(benchmark::State& s) {
  component(s, modeled("dynamics/cart_pole", "task/cart_pole/swingup"), vec({1}));
}
void BM_CartPole_Bare(benchmark::State& st) {
  const double* u = action({1});
  bare<5>(
      st,
      [](std::array<double, 5>* x) {
        *x = {0, M_PI, 0, 0, 0};
      },
      [u](std::array<double, 5>* x, double* r) {
        for (int i = 0; i < 5; ++i)
          rk4<5>(x, 0.01, [u](const std::array<double, 5>& s, std::array<double, 5>* d) {
            cart_pole_deriv(s, d, u[0]);
          });
        const double a = upright((*x)[1]);
        const bool failed = std::fabs((*x)[0]) > 2.4;
        *r = -2 * (*x)[0] * (*x)[0] - 0.1 * (*x)[2] * (*x)[2] - a * a - 0.1 * (*x)[3] * (*x)[3] -
             (failed ? 10000 : 0);
        return failed || (*x)[4] > 9.99;
      });
}

// Cart-double-pole balancing.
void BM_CartDoublePole_Component(benchmark::State& s) {
  component(s, modeled("dynamics/cart_double_pole", "task/cart_double_pole/balancing"), vec({0}));
}
void BM_CartDoublePole_Bare(benchmark::State& st) {
  const double m = 0.5, m1 = 0.5, m2 = 0.5, l1 = 0.3, l2 = 0.3, L1 = 0.6, L2 = 0.6, g = 9.82;
  const double J1 = m1 * L1 * L1 / 3, J2 = m2 * L2 * L2 / 3;
  const double h1 = m + m1 + m2, h2 = m1 * l1 + m2 * L1, h3 = m2 * l2,
               h4 = m1 * l1 * l1 + m2 * L1 * L1 + J1, h5 = m2 * l2 * L1, h6 = m2 * l2 * l2 + J2,
               h7 = (m1 * l1 + m2 * L1) * g, h8 = m2 * l2 * g;
  const double* u = action({0});
  auto f = [=](const std::array<double, 7>& s, std::array<double, 7>* d) {
    const double c1 = std::cos(s[1]), s1 = std::sin(s[1]), c2 = std::cos(s[2]), s2 = std::sin(s[2]);
    const double c12 = std::cos(s[1] - s[2]), s12 = std::sin(s[1] - s[2]);
    Eigen::Matrix3d M;
    M << h1, h2 * c1, h3 * c2, h2 * c1, h4, h5 * c12, h3 * c2, h5 * c12, h6;
    const Eigen::Vector3d rhs(u[0] + h2 * s1 * s[4] * s[4] + h3 * s2 * s[5] * s[5],
                              -h5 * s12 * s[5] * s[5] + h7 * s1, h5 * s12 * s[4] * s[4] + h8 * s2);
    const Eigen::Vector3d a = M.ldlt().solve(rhs);
    *d = {s[3], s[4], s[5], a[0], a[1], a[2], 1};
  };
  bare<7>(
      st, [](std::array<double, 7>* x) { *x = {0, 0.003, 0, 0, 0, 0, 0}; },
      [&](std::array<double, 7>* x, double* r) {
        const std::array<double, 7> prev = *x;
        for (int i = 0; i < 5; ++i) rk4<7>(x, 0.01, f);
        const bool failed =
            std::fabs((*x)[0]) > 2.4 || std::fabs((*x)[1]) > 0.7 || std::fabs((*x)[2]) > 0.7;
        *r = failed ? 0 : 6.2 - std::fabs(prev[0]) - std::fabs(prev[1]) - std::fabs(prev[2]);
        return failed || (*x)[6] > 9.99;
      });
}

// Acrobot balancing.
void BM_Acrobot_Component(benchmark::State& s) {
  component(s, modeled("dynamics/acrobot", "task/acrobot/balancing"), vec({0.1}));
}
void BM_Acrobot_Bare(benchmark::State& st) {
  const double* u = action({0.1});
  auto f = [u](const std::array<double, 5>& s, std::array<double, 5>* d) {
    const double t1 = s[0], t2 = s[1], w1 = s[2], w2 = s[3], s2 = std::sin(t2), c2 = std::cos(t2);
    const double phi2 = 0.5 * 9.8 * std::cos(t1 + t2 - M_PI / 2);
    const double phi1 =
        -0.5 * w2 * w2 * s2 - 2 * 0.5 * w2 * w1 * s2 + 1.5 * 9.8 * std::cos(t1 - M_PI / 2) + phi2;
    const double d2 = (0.25 + 0.5 * c2) + 1, d1 = 0.25 + (1 + 0.25 + c2) + 2;
    double a2 = (u[0] + d2 / d1 * phi1 - 0.5 * w1 * w1 * s2 - phi2) / (0.25 + 1 - d2 * d2 / d1);
    double a1 = -(d2 * a2 + phi1) / d1;
    if (w1 > 4 * M_PI) a1 = std::min(a1, 0.0);
    if (w1 < -4 * M_PI) a1 = std::max(a1, 0.0);
    if (w2 > 9 * M_PI) a2 = std::min(a2, 0.0);
    if (w2 < -9 * M_PI) a2 = std::max(a2, 0.0);
    *d = {w1, w2, a1, a2, 1};
  };
  bare<5>(
      st,
      [](std::array<double, 5>* x) {
        *x = {M_PI + 0.002, 0.001, 0, 0, 0};
      },
      [&](std::array<double, 5>* x, double* r) {
        for (int i = 0; i < 5; ++i) rk4<5>(x, 0.01, f);
        const double d12 = 12 * M_PI / 180;
        const bool failed = std::fabs((*x)[0] - M_PI) > d12 || std::fabs((*x)[1]) > d12;
        *r = failed ? 0 : 1;
        return failed || (*x)[4] > 20;
      });
}

// Two-link manipulator balancing.
void BM_Tlm_Component(benchmark::State& s) {
  component(s, modeled("dynamics/tlm", "task/tlm/balancing"), vec({0.5, -0.3}));
}
void BM_Tlm_Bare(benchmark::State& st) {
  const double p1 = 1.25 * 0.04 + 0.8 * 0.16 + 0.066, p2 = 0.8 * 0.04 + 0.043, p3 = 0.8 * 0.4 * 0.2;
  const double* u = action({0.5, -0.3});
  auto f = [=](const std::array<double, 5>& s, std::array<double, 5>* d) {
    const double c2 = std::cos(s[1]), s2 = std::sin(s[1]), w1 = s[2], w2 = s[3];
    const double m11 = p1 + p2 + 2 * p3 * c2, m12 = p2 + p3 * c2, m22 = p2;
    const double r1 = u[0] - ((0.08 - p3 * w2 * s2) * w1 - p3 * (w1 + w2) * s2 * w2);
    const double r2 = u[1] - (p3 * w1 * s2 * w1 + 0.02 * w2);
    const double det = m11 * m22 - m12 * m12;
    double a1 = (m22 * r1 - m12 * r2) / det, a2 = (m11 * r2 - m12 * r1) / det;
    if ((w1 > 2 * M_PI && a1 > 0) || (w1 < -2 * M_PI && a1 < 0)) a1 = 0;
    if ((w2 > 2 * M_PI && a2 > 0) || (w2 < -2 * M_PI && a2 < 0)) a2 = 0;
    *d = {w1, w2, a1, a2, 1};
  };
  bare<5>(
      st,
      [](std::array<double, 5>* x) {
        *x = {1, 2, 0, 0, 0};
      },
      [&](std::array<double, 5>* x, double* r) {
        for (int i = 0; i < 5; ++i) rk4<5>(x, 0.01, f);
        const double a1 = upright((*x)[0]), a2 = upright((*x)[1]);
        *r = -a1 * a1 - 0.05 * (*x)[2] * (*x)[2] - a2 * a2 - 0.05 * (*x)[3] * (*x)[3];
        return (*x)[4] > 3;
      });
}

// Flyer2D regulator.
void BM_Flyer2d_Component(benchmark::State& s) {
  component(s, modeled("dynamics/flyer2d", "task/flyer2d/regulator"), vec({-0.0095, -0.0095}));
}
void BM_Flyer2d_Bare(benchmark::State& st) {
  const double* u = action({-0.0095, -0.0095});
  auto f = [u](const std::array<double, 7>& s, std::array<double, 7>* d) {
    const double T = 1 + u[0] + u[1], I = 0.1 * 4 * 0.01 / 12;
    double xr = s[3], yr = s[4], xa = -T * std::sin(s[2]) / 0.1,
           ya = T * std::cos(s[2]) / 0.1 - 9.81;
    if (s[0] > 1 && xr > 0) {
      xr = 0;
      if (xa > 0) xa = 0;
    } else if (s[0] < -1 && xr < 0) {
      xr = 0;
      if (xa < 0) xa = 0;
    }
    if (s[1] > 1 && yr > 0) {
      yr = 0;
      if (ya > 0) ya = 0;
    } else if (s[1] < -1 && yr < 0) {
      yr = 0;
      if (ya < 0) ya = 0;
    }
    *d = {xr, yr, s[5], xa, ya, (u[1] - u[0]) * 0.1 / I, 1};
  };
  bare<7>(
      st, [](std::array<double, 7>* x) { *x = {0.05, -0.05, 0.02, 0, 0, 0, 0}; },
      [&](std::array<double, 7>* x, double* r) {
        const std::array<double, 7> prev = *x;
        for (int i = 0; i < 5; ++i) rk4<7>(x, 0.01, f);
        const double th = std::fmod(prev[2], M_PI);
        *r = -0.5 * (prev[0] * prev[0] + prev[1] * prev[1] + th * th) -
             0.005 * (u[0] * u[0] + u[1] * u[1]);
        return (*x)[6] > 2.99 || std::fabs((*x)[0]) >= 1 || std::fabs((*x)[1]) >= 1;
      });
}

// Mountain world regulator.
const char* kMap = "map:\n  type: mapping/puddle\n  seed: 3\n  smoothing: 0.08\n  steepness: 2\n";
void BM_Mountain_Component(benchmark::State& s) {
  component(s,
            std::string(kMap) +
                modeled("dynamics/mountain", "task/mountain/regulator", 0.05, "      map: map\n"),
            vec({0.5, 0.5}));
}
void BM_Mountain_Bare(benchmark::State& st) {
  ConfigTree tree;
  tree.load_string(kMap, "bench.yaml");
  tree.instantiate();
  const PuddleMap* map = tree.get<PuddleMap>("map");
  const double* u = action({0.5, 0.5});
  auto f = [map, u](const std::array<double, 5>& s, std::array<double, 5>* d) {
    const double x = s[0], y = s[1];
    const double ax = std::atan2(map->height(x + 0.01, y) - map->height(x - 0.01, y), 0.02);
    const double ay = std::atan2(map->height(x, y + 0.01) - map->height(x, y - 0.01), 0.02);
    double xa = (u[0] / 1 - 1 * (0.05 * s[2] + std::sin(ax))) * std::cos(ax),
           ya = (u[1] / 1 - 1 * (0.05 * s[3] + std::sin(ay))) * std::cos(ay);
    if (x < 0) xa -= 1000 * x;
    if (x > 1) xa -= 1000 * (x - 1);
    if (y < 0) ya -= 1000 * y;
    if (y > 1) ya -= 1000 * (y - 1);
    *d = {s[2], s[3], xa, ya, 1};
  };
  bare<5>(
      st,
      [](std::array<double, 5>* x) {
        *x = {0.1, 0.1, 0, 0, 0};
      },
      [&](std::array<double, 5>* x, double* r) {
        const std::array<double, 5> prev = *x;
        for (int i = 0; i < 5; ++i) rk4<5>(x, 0.01, f);
        *r = -0.5 * ((prev[0] - 0.9) * (prev[0] - 0.9) + (prev[1] - 0.9) * (prev[1] - 0.9)) -
             0.005 * (u[0] * u[0] + u[1] * u[1]);
        return (*x)[4] > 20;
      });
}

// Puddle world regulator.
void BM_Puddle_Component(benchmark::State& s) {
  component(
      s,
      std::string(kMap) +
          "environment:\n  type: environment/modeled\n  model:\n    type: model/puddle\n"
          "    map: map\n    drag: 0.5\n  task:\n    type: task/puddle/regulator\n    map: map\n",
      vec({0.5, 0.5}));
}
void BM_Puddle_Bare(benchmark::State& st) {
  ConfigTree tree;
  tree.load_string(kMap, "bench.yaml");
  tree.instantiate();
  const PuddleMap* map = tree.get<PuddleMap>("map");
  const double* u = action({0.5, 0.5});
  bare<5>(
      st,
      [](std::array<double, 5>* x) {
        *x = {0.1, 0.1, 0, 0, 0};
      },
      [&](std::array<double, 5>* x, double* r) {
        auto& s = *x;
        const double depth = map->height(s[0], s[1]);
        const double rho = std::pow(0.5 + 0.5 * depth, 0.2);
        *r = -0.5 * ((s[0] - 0.9) * (s[0] - 0.9) + (s[1] - 0.9) * (s[1] - 0.9)) -
             0.005 * (u[0] * u[0] + u[1] * u[1]) - depth;
        for (int i = 0; i < 5; ++i) {
          s[0] += 0.01 * s[2];
          s[1] += 0.01 * s[3];
          s[2] = (s[2] + 0.01 * u[0]) * rho;
          s[3] = (s[3] + 0.01 * u[1]) * rho;
          s[4] += 0.01;
          for (int d = 0; d < 2; ++d)
            if ((s[d] < 0 && s[d + 2] < 0) || (s[d] > 1 && s[d + 2] > 0)) s[d + 2] *= -0.5;
        }
        return s[4] > 20;
      });
}

// Windy gridworld.
void BM_Windy_Component(benchmark::State& s) {
  component(s,
            "environment:\n  type: environment/modeled\n  model:\n    type: model/windy\n"
            "  task:\n    type: task/windy/movement\n",
            vec({2}));
}
void BM_Windy_Bare(benchmark::State& st) {
  static const int wind[10] = {0, 0, 0, 1, 1, 1, 2, 2, 1, 0};
  const double* u = action({2});
  bare<3>(
      st,
      [](std::array<double, 3>* x) {
        *x = {0, 3, 0};
      },
      [u](std::array<double, 3>* x, double* r) {
        int X = static_cast<int>((*x)[0]), Y = static_cast<int>((*x)[1]);
        const int w = wind[X];
        switch (static_cast<int>(u[0])) {
          case 0:
            ++Y;
            break;
          case 1:
            --Y;
            break;
          case 2:
            ++X;
            break;
          default:
            --X;
        }
        Y += w;
        (*x)[0] = std::clamp(X, 0, 9);
        (*x)[1] = std::clamp(Y, 0, 6);
        *r = -1;
        return false;  // the constant "right" action never reaches the goal (nor does the
                       // component)
      });
}

// Pinball movement.
void BM_Pinball_Component(benchmark::State& s) {
  component(s,
            "environment:\n  type: environment/modeled\n  model:\n    type: model/pinball\n"
            "  task:\n    type: task/pinball/movement\n",
            vec({0.5, 1}));
}
void BM_Pinball_Bare(benchmark::State& st) {
  struct P {
    double x, y;
  };
  static const P polys[3][4] = {{{0, 0}, {0, 1}, {1, 1}, {1, 0}},
                                {{0.2, 0}, {0.4, 0}, {0.4, 0.8}, {0.2, 0.8}},
                                {{0.6, 0.2}, {0.8, 0.2}, {0.8, 1.0}, {0.6, 1.0}}};
  const double* u = action({0.5, 1});
  bare<5>(
      st,
      [](std::array<double, 5>* x) {
        *x = {0.1, 0.1, 0, 0, 0};
      },
      [u](std::array<double, 5>* x, double* r) {
        auto& s = *x;
        for (int i = 0; i < 5; ++i) {
          s[0] += s[2] * 0.01;
          s[1] += s[3] * 0.01;
          s[2] += u[0] * 0.01;
          s[3] += u[1] * 0.01;
          for (const auto& poly : polys) {
            const double px = s[0], py = s[1];
            for (int k = 0; k < 4; ++k) {
              const P& a = poly[(k + 3) % 4];
              const P& b = poly[k];
              const double lx = b.x - a.x, ly = b.y - a.y, l2 = lx * lx + ly * ly;
              const double ex = (px - a.x) * lx, ey = (py - a.y) * ly;
              const double t = std::sqrt(ex * ex + ey * ey) / l2;
              const double dx = t > 1 ? px - b.x : px - (a.x + t * lx),
                           dy = t > 1 ? py - b.y : py - (a.y + t * ly);
              if (std::sqrt(dx * dx + dy * dy) < 0.01 && ly * s[2] - lx * s[3] < 0) {
                const double phi = 2 * std::atan2(-lx, ly) - std::atan2(s[3], s[2]) + M_PI;
                const double v = 0.5 * std::sqrt(s[2] * s[2] + s[3] * s[3]);
                s[2] = v * std::cos(phi);
                s[3] = v * std::sin(phi);
              }
            }
          }
        }
        s[4] += 0.05;
        const bool goal = std::fabs(s[0] - 0.9) < 0.05 && std::fabs(s[1] - 0.9) < 0.05;
        *r = goal ? 100 : -1;
        return goal || s[4] > 10;
      });
}

// Compass walker on its passive gait, with the same heel-strike search.
void BM_CompassWalker_Component(benchmark::State& s) {
  component(s,
            "environment:\n  type: environment/modeled\n  model:\n    type: model/compass_walker\n"
            "  task:\n    type: task/compass_walker/walk\n",
            vec({0}));
}
void BM_CompassWalker_Bare(benchmark::State& st) {
  using W = std::array<double, 4>;
  const double g = 0.004;
  const double* u = action({0});
  auto f = [g, u](const W& w, W* d) {
    const double tdd = std::sin(w[0] - g);
    *d = {w[2], w[3], tdd, std::sin(w[1]) * (w[2] * w[2] - std::cos(w[0] - g)) + tdd + u[0]};
  };
  auto foot = [](const W& w) { return std::cos(w[0]) - std::cos(w[0] - w[1]); };
  // State: theta, phi, thetad, phid, changed, foot_x, t (time in microseconds kept as double).
  bare<7>(
      st, [](std::array<double, 7>* x) { *x = {0.1534, 0.3068, -0.1561, -0.0073, 0, 0, 0}; },
      [&](std::array<double, 7>* x, double* r) {
        W w = {(*x)[0], (*x)[1], (*x)[2], (*x)[3]};
        bool changed = false;
        for (int i = 0; i < 20; ++i) {
          const W before = w;
          rk4<4>(&w, 0.01, f);
          double y0 = foot(before), y1 = foot(w);
          if (y0 >= 0 && y1 < 0 && std::signbit(before[1]) == std::signbit(w[1]) && w[2] < 0 &&
              w[1] < 0) {
            W lo = before, trial = before;
            double t0 = 0, t1 = 0.01, tt = 0;
            for (int it = 0; it < 10; ++it) {
              const double dt = (t1 - t0) * y0 / (y0 - y1);
              trial = lo;
              rk4<4>(&trial, dt, f);
              tt = t0 + dt;
              const double y = foot(trial);
              if (std::fabs(y) < 1e-11) break;
              if (y > 0) {
                lo = trial;
                t0 = tt;
                y0 = y;
              } else {
                t1 = tt;
                y1 = y;
              }
            }
            const double c2 = std::cos(2 * trial[0]);
            (*x)[5] += std::sin(trial[0] - trial[1]) - std::sin(trial[0]);
            w = {-trial[0], -2 * trial[0], trial[2] * c2, trial[2] * c2 * (1 - c2)};
            if (0.01 - tt > 0) rk4<4>(&w, 0.01 - tt, f);
            changed = true;
          }
        }
        (*x)[0] = w[0], (*x)[1] = w[1], (*x)[2] = w[2], (*x)[3] = w[3];
        (*x)[4] = changed;
        (*x)[6] += 200000;
        const bool fallen = std::fabs(w[0]) > M_PI / 8 || std::fabs(w[1] - 2 * w[0]) > M_PI / 4;
        *r = fallen ? -100 : (changed ? std::min(200 * std::sin(w[0]), 30.0) : -1);
        return fallen || (*x)[6] > 100e6;
      });
}

// Swimmer reaching (3 segments).
void BM_Swimmer_Component(benchmark::State& s) {
  component(s,
            "environment:\n  type: environment/modeled\n  model:\n    type: model/dynamical\n"
            "    control_step: 0.05\n    integration_steps: 5\n    dynamics:\n      type: "
            "dynamics/swimmer\n"
            "      segments: 3\n  task:\n    type: task/swimmer/reaching\n    segments: 3\n",
            vec({1, -1}));
}
void BM_Swimmer_Bare(benchmark::State& st) {
  constexpr int d = 3;
  using M3 = Eigen::Matrix3d;
  using V3 = Eigen::Vector3d;
  M3 Q = -M3::Identity(), A = M3::Identity();
  for (int i = 0; i + 1 < d; ++i) Q(i, i + 1) = A(i, i + 1) = 1;
  Q.row(d - 1).setOnes();
  A(d - 1, d - 1) = 0;
  const M3 P = Q.inverse() * A / 2, G = P.transpose() * P;
  const double* u = action({1, -1});
  auto f = [&](const std::array<double, 11>& x, std::array<double, 11>* xd) {
    V3 c, s, w;
    for (int i = 0; i < d; ++i)
      c[i] = std::cos(x[2 + i]), s[i] = std::sin(x[2 + i]), w[i] = x[7 + i];
    const V3 vx = (P * (-w.cwiseProduct(s))).array() + x[5];
    const V3 vy = (P * w.cwiseProduct(c)).array() + x[6];
    const V3 vn = -s.cwiseProduct(vx) + c.cwiseProduct(vy),
             vt = c.cwiseProduct(vx) + s.cwiseProduct(vy);
    M3 E3;
    V3 rhs;
    for (int i = 0; i < d; ++i) {
      double e1 = 0, e2n = 0, e2t = 0;
      for (int j = 0; j < d; ++j) {
        const double gij = G(i, j), pji = P(j, i);
        const double xij = -s[i] * gij * c[j] + c[i] * gij * s[j],
                     yij = -c[i] * gij * s[j] + s[i] * gij * c[j];
        e1 += (xij * w[j] + w[i] * yij) * w[j];
        e2n += (s[i] * pji * s[j] + c[i] * pji * c[j]) * vn[j];
        e2t += (-s[i] * pji * c[j] + c[i] * pji * s[j]) * vt[j];
        E3(i, j) = s[i] * gij * s[j] + c[i] * gij * c[j];
      }
      E3(i, i) += 1.0 / 12;
      const double torque = (i < d - 1 ? u[i] : 0) - (i > 0 ? u[i - 1] : 0);
      rhs[i] = e1 - 7.5 * e2n - 7.5 * w[i] / 12 - 0.3 * e2t + torque;
    }
    const V3 acc = E3.ldlt().solve(rhs);
    *xd = {x[5],
           x[6],
           w[0],
           w[1],
           w[2],
           -(7.5 * vn.dot(-s) + 0.3 * vt.dot(c)) / 3,
           -(7.5 * vn.dot(c) + 0.3 * vt.dot(s)) / 3,
           acc[0],
           acc[1],
           acc[2],
           1};
  };
  bare<11>(
      st, [](std::array<double, 11>* x) { *x = {15, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}; },
      [&](std::array<double, 11>* x, double* r) {
        for (int i = 0; i < 5; ++i) rk4<11>(x, 0.01, f);
        const double d2 = (*x)[0] * (*x)[0] + (*x)[1] * (*x)[1];
        *r = -d2 / std::sqrt(d2 + 1) - 0.01 * (u[0] * u[0] + u[1] * u[1]);
        return (*x)[10] > 20;
      });
}

BENCHMARK(BM_CartPole_Component);
BENCHMARK(BM_CartPole_Bare);
BENCHMARK(BM_CartDoublePole_Component);
BENCHMARK(BM_CartDoublePole_Bare);
BENCHMARK(BM_Acrobot_Component);
BENCHMARK(BM_Acrobot_Bare);
BENCHMARK(BM_Tlm_Component);
BENCHMARK(BM_Tlm_Bare);
BENCHMARK(BM_Flyer2d_Component);
BENCHMARK(BM_Flyer2d_Bare);
BENCHMARK(BM_Mountain_Component);
BENCHMARK(BM_Mountain_Bare);
BENCHMARK(BM_Puddle_Component);
BENCHMARK(BM_Puddle_Bare);
BENCHMARK(BM_Windy_Component);
BENCHMARK(BM_Windy_Bare);
BENCHMARK(BM_Pinball_Component);
BENCHMARK(BM_Pinball_Bare);
BENCHMARK(BM_CompassWalker_Component);
BENCHMARK(BM_CompassWalker_Bare);
BENCHMARK(BM_Swimmer_Component);
BENCHMARK(BM_Swimmer_Bare);

}  // namespace
}  // namespace grl
