// grl_env_trace CONFIG SEED A1 A2 ...: starts the configuration's environment and applies the
// actions (one number each, for a one-dimensional action), printing every observation, reward,
// terminal code and tau with 17 significant digits. The Python tests compare the bindings with it.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "grl/core/tree.h"
#include "grl/environments/environment.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: grl_env_trace CONFIG SEED ACTION...\n");
    return 2;
  }
  try {
    grl::ConfigTree::Options options;
    options.seed = std::strtoull(argv[2], nullptr, 10);
    options.seed_given = true;
    grl::ConfigTree tree(options);
    tree.load_file(argv[1]);
    tree.instantiate();
    auto* env = tree.get<grl::Environment>("environment");
    if (env == nullptr) env = tree.get<grl::Environment>("experiment/environment");
    if (env == nullptr) throw std::runtime_error("no environment");
    grl::Observation obs;
    env->start(0, &obs);
    auto print = [](const grl::Vector& v) {
      for (Eigen::Index i = 0; i < v.size(); ++i) std::printf("%s%.17g", i ? " " : "", v[i]);
    };
    print(obs.v);
    std::printf("\n");
    for (int k = 3; k < argc; ++k) {
      grl::Vector a = grl::Vector::Constant(1, std::strtod(argv[k], nullptr));
      double reward;
      int terminal;
      const double tau = env->step(a, &obs, &reward, &terminal);
      print(obs.v);
      std::printf(" %.17g %d %.17g\n", reward, terminal, tau);
      if (terminal) break;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grl_env_trace: %s\n", e.what());
    return 1;
  }
  return 0;
}
