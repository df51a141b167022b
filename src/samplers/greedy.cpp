// sampler/greedy and sampler/epsilon_greedy (algorithm facts B.6).
#include <cmath>

#include "grl/core/text.h"
#include "grl/samplers/sampler.h"

namespace grl {

// The index of the maximum; with `random_ties`, uniformly among all exact maxima.
size_t greedy_index(const Vector& values, bool random_ties, Rng& rng) {
  const Eigen::Index n = values.size();
  if (n == 0) return 0;
  Eigen::Index best = 0;
  double max = values[0];
  Eigen::Index ties = 1;
  for (Eigen::Index i = 1; i < n; ++i) {
    if (values[i] > max) {
      max = values[i];
      best = i;
      ties = 1;
    } else if (values[i] == max) {
      ++ties;
    }
  }
  if (!random_ties || ties == 1) return static_cast<size_t>(best);
  Eigen::Index pick = static_cast<Eigen::Index>(rng.integer(static_cast<uint64_t>(ties)));
  for (Eigen::Index i = best; i < n; ++i) {
    if (values[i] == max && pick-- == 0) return static_cast<size_t>(i);
  }
  return static_cast<size_t>(best);
}

namespace {

void greedy_distribution(const Vector& values, Vector* dist, bool random_ties) {
  dist->setZero(values.size());
  if (values.size() == 0) return;
  const double max = values.maxCoeff();
  if (!random_ties) {
    Eigen::Index best;
    values.maxCoeff(&best);
    (*dist)[best] = 1;
    return;
  }
  const double ties = static_cast<double>((values.array() == max).count());
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (values[i] == max) (*dist)[i] = 1.0 / ties;
}

class GreedySampler : public Sampler {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("rand_max", "In case of multiple maximum values select a random index among them", 1)
                          .range(0, 1));
  }

  void configure(Configuration& config) override { rand_max_ = config.get<bool>("rand_max"); }

  size_t sample(double time, const Vector& values, ActionType* type) override {
    *type = ActionType::kGreedy;
    return greedy_index(values, rand_max_, rng());
  }

  void distribution(const Vector& values, Vector* dist) const override {
    greedy_distribution(values, dist, rand_max_);
  }

 protected:
  bool rand_max_ = true;
};

GRL_REGISTER_TYPE(GreedySampler, "sampler/greedy", "Maximum search");

class EpsilonGreedySampler : public GreedySampler {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    GreedySampler::request(role, config);
    config->push_back(CRP::Vec("epsilon", "Exploration rate (can be defined per action)", Vector::Constant(1, 0.05))
                          .range(0, 1)
                          .online());
    config->push_back(CRP::Double("decay_rate", "Multiplicative decay of epsilon per episode", 1).range(0, 1));
    config->push_back(CRP::Double("decay_min", "Lower limit of the epsilon decay factor", 0).range(0, 1));
  }

  void configure(Configuration& config) override {
    GreedySampler::configure(config);
    epsilon_ = config.get<Vector>("epsilon");
    if (epsilon_.size() == 0) throw ConfigError("'epsilon' is empty", path());
    decay_rate_ = config.get<double>("decay_rate");
    decay_min_ = config.get<double>("decay_min");
    decay_ = 1;
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") decay_ = 1;
    if (config.has("epsilon")) epsilon_ = config.get<Vector>("epsilon");
  }

  size_t sample(double time, const Vector& values, ActionType* type) override {
    if (time == 0) decay_ = std::max(decay_ * decay_rate_, decay_min_);
    const Eigen::Index n = values.size();
    const double r = rng().uniform();
    if (epsilon_.size() == 1) {
      if (r < decay_ * epsilon_[0]) {
        *type = ActionType::kExploratory;
        return static_cast<size_t>(rng().integer(static_cast<uint64_t>(n)));
      }
    } else {
      check_size(n);
      Eigen::Index eligible = 0;
      for (Eigen::Index a = 0; a < n; ++a) eligible += r < decay_ * epsilon_[a];
      if (eligible > 0) {
        Eigen::Index pick = static_cast<Eigen::Index>(rng().integer(static_cast<uint64_t>(eligible)));
        for (Eigen::Index a = 0; a < n; ++a) {
          if (r < decay_ * epsilon_[a] && pick-- == 0) {
            *type = ActionType::kExploratory;
            return static_cast<size_t>(a);
          }
        }
      }
    }
    *type = ActionType::kGreedy;
    return greedy_index(values, rand_max_, rng());
  }

  void distribution(const Vector& values, Vector* dist) const override {
    const Eigen::Index n = values.size();
    greedy_distribution(values, dist, rand_max_);
    if (epsilon_.size() == 1) {
      const double e = decay_ * epsilon_[0];
      *dist = (1 - e) * *dist + Vector::Constant(n, e / static_cast<double>(n));
      return;
    }
    check_size(n);
    // Per-action epsilon: with r ~ U(0,1), the eligible set is {a : r < decay*eps_a}; sort the
    // thresholds and integrate over r.
    std::vector<std::pair<double, Eigen::Index>> t;
    for (Eigen::Index a = 0; a < n; ++a) t.emplace_back(std::min(1.0, decay_ * epsilon_[a]), a);
    std::sort(t.begin(), t.end());
    Vector explore = Vector::Zero(n);
    double lower = 0;
    for (size_t k = 0; k < t.size(); ++k) {
      const double upper = t[k].first;
      if (upper > lower) {
        // r in [lower, upper): eligible = actions t[k..end)
        const double share = (upper - lower) / static_cast<double>(t.size() - k);
        for (size_t j = k; j < t.size(); ++j) explore[t[j].second] += share;
      }
      lower = std::max(lower, upper);
    }
    const double greedy_mass = 1 - lower;
    *dist = greedy_mass * *dist + explore;
  }

 private:
  void check_size(Eigen::Index n) const {
    if (epsilon_.size() != n) {
      throw ConfigError("'epsilon' has " + std::to_string(epsilon_.size()) + " entries but there are " +
                            std::to_string(n) + " actions",
                        path());
    }
  }

  Vector epsilon_;
  double decay_rate_ = 1, decay_min_ = 0, decay_ = 1;
};

GRL_REGISTER_TYPE(EpsilonGreedySampler, "sampler/epsilon_greedy",
                  "Maximum search with a uniform random chance of non-maximums");

}  // namespace
}  // namespace grl
