// optimizer/cma and optimizer/rwa (manual N.1, N.2, algorithm facts B.11): black-box optimisers of
// the parameters of a parameterized policy prototype, for agent/black_box.
//
// Both keep the prototype at the best single candidate seen so far (by reported reward; the
// prototype's initial parameters before any report), so that a test agent acting with the
// prototype always runs the best policy found.
//
// * optimizer/cma: CMA-ES (cma_es.h) started at the prototype's parameters with initial standard
//   deviation `sigma` (one value = the same for every parameter) and population `population`
//   (0 = 4 + floor(3 ln n)); fitness = -reward. After every candidate of a generation has been
//   reported the distribution is updated and the next generation sampled.
// * optimizer/rwa: reward-weighted averaging. Each generation evaluates `lambda` offspring
//   theta_j = mean + sigma (.) N(0, I); the `mu` best of the previous parents and the offspring
//   become the parents, and the new mean is their average weighted by (R_i - R_min) (equal
//   weights when all rewards are equal), R_min the lowest parent reward.
#include <algorithm>
#include <numeric>

#include "cma_es.h"
#include "grl/core/text.h"
#include "grl/optimizers/optimizer.h"
#include "grl/policies/policy.h"

namespace grl {
namespace {

class PolicyOptimizer : public Optimizer {
 public:
  void configure(Configuration& config) override {
    policy_ = &config.require<ParameterizedPolicy>("policy");
    start_ = policy_->params();
    if (start_.size() == 0) throw ConfigError("the policy has no parameters to optimise", path());
    const Vector s = config.get<Vector>("sigma");
    if (s.size() != 1 && s.size() != start_.size()) {
      throw ConfigError("'sigma' should have 1 or " + std::to_string(start_.size()) + " elements (one per policy parameter), found " +
                            text::format_vector(s),
                        path());
    }
    sigma_ = s.size() == 1 ? Vector::Constant(start_.size(), s[0]) : s;
    if ((sigma_.array() <= 0).any()) throw ConfigError("'sigma' must be positive", path());
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") restart();
  }

  const Vector& best() const override { return best_; }
  ParameterizedPolicy& policy() override { return *policy_; }
  size_t size() const override { return candidates_.size(); }
  const Vector& candidate(size_t i) const override { return candidates_.at(i); }

  void report(size_t i, double reward) override {
    if (i >= candidates_.size()) throw ConfigError("candidate " + std::to_string(i) + " does not exist", path());
    if (!reported_[i]) ++count_;
    reported_[i] = true;
    rewards_[i] = reward;
    if (reward > best_reward_) {
      best_reward_ = reward;
      best_ = candidates_[i];
      policy_->set_params(best_);
    }
    if (count_ == candidates_.size()) {
      next_generation();
      std::fill(reported_.begin(), reported_.end(), false);
      count_ = 0;
    }
  }

 protected:
  virtual void restart() = 0;
  virtual void next_generation() = 0;

  void begin(size_t population) {
    best_ = start_;
    best_reward_ = -kInf;
    policy_->set_params(best_);
    candidates_.assign(population, start_);
    rewards_.assign(population, 0.0);
    reported_.assign(population, false);
    count_ = 0;
  }

  ParameterizedPolicy* policy_ = nullptr;
  Vector start_, sigma_, best_;
  double best_reward_ = -kInf;
  std::vector<Vector> candidates_;
  std::vector<double> rewards_;
  std::vector<bool> reported_;
  size_t count_ = 0;
};

class CmaOptimizer : public PolicyOptimizer {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("population", "Population size (0 = 4 + floor(3 ln n))", 0));
    config->push_back(CRP::Vec("sigma", "Initial standard deviation (a single-element vector will be replicated)",
                               Vector::Ones(1)));
    config->push_back(CRP::Obj("policy", "mapping/policy/parameterized", "Control policy prototype"));
  }

  void configure(Configuration& config) override {
    PolicyOptimizer::configure(config);
    population_ = config.get<int>("population");
    if (population_ == 1) throw ConfigError("'population' must be at least 2 (or 0 for the default)", path());
    restart();
  }

 private:
  void restart() override {
    cma_.init(start_, sigma_, population_);
    begin(static_cast<size_t>(cma_.lambda()));
    candidates_ = cma_.sample(rng());
  }

  void next_generation() override {
    fitness_.resize(rewards_.size());
    for (size_t i = 0; i < rewards_.size(); ++i) fitness_[i] = -rewards_[i];
    cma_.update(fitness_);
    candidates_ = cma_.sample(rng());
  }

  int population_ = 0;
  CmaEs cma_;
  std::vector<double> fitness_;
};

GRL_REGISTER_TYPE(CmaOptimizer, "optimizer/cma", "Covariance matrix adaptation black-box optimizer");

class RwaOptimizer : public PolicyOptimizer {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("mu", "Parent population size", 1).min(1));
    config->push_back(CRP::Int("lambda", "Offspring population size", 1).min(1));
    config->push_back(CRP::Vec("sigma", "Standard deviation of exploration", Vector::Ones(1)));
    config->push_back(CRP::Obj("policy", "mapping/policy/parameterized", "Control policy prototype"));
  }

  void configure(Configuration& config) override {
    PolicyOptimizer::configure(config);
    mu_ = config.get<size_t>("mu");
    lambda_ = config.get<size_t>("lambda");
    restart();
  }

 private:
  void restart() override {
    mean_ = start_;
    parents_.clear();
    begin(lambda_);
    sample();
  }

  void sample() {
    for (Vector& c : candidates_) {
      c.resize(mean_.size());
      for (Eigen::Index i = 0; i < mean_.size(); ++i) c[i] = mean_[i] + sigma_[i] * rng().normal();
    }
  }

  void next_generation() override {
    for (size_t i = 0; i < candidates_.size(); ++i) parents_.emplace_back(rewards_[i], candidates_[i]);
    std::stable_sort(parents_.begin(), parents_.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    if (parents_.size() > mu_) parents_.resize(mu_);
    const double low = parents_.back().first;
    double total = 0;
    for (const auto& p : parents_) total += p.first - low;
    mean_.setZero();
    for (const auto& p : parents_) {
      const double w = total > 0 ? (p.first - low) / total : 1.0 / static_cast<double>(parents_.size());
      mean_ += w * p.second;
    }
    sample();
  }

  size_t mu_ = 1, lambda_ = 1;
  Vector mean_;
  std::vector<std::pair<double, Vector>> parents_;
};

GRL_REGISTER_TYPE(RwaOptimizer, "optimizer/rwa", "Reward weighted averaging black-box optimizer");

}  // namespace
}  // namespace grl
