// CMA-ES after Hansen's tutorial on the sphere and Rosenbrock functions, the optimizer/cma and
// optimizer/rwa components on a parameterized policy, and agent/black_box's bookkeeping.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/agents/agent.h"
#include "grl/optimizers/optimizer.h"
#include "grl/policies/policy.h"
#include "optimizers/cma_es.h"
#include "solvers/model_test_util.h"

namespace grl::testing {
namespace {

double sphere(const Vector& x) { return x.squaredNorm(); }

double rosenbrock(const Vector& x) {
  double f = 0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
    f += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
  return f;
}

// Runs CMA-ES until f < target or `max_evals`; returns the best f.
template <class F>
double minimise(F f, const Vector& start, double sigma, double target, int64_t max_evals, int64_t* evals) {
  CmaEs cma(start, Vector::Constant(1, sigma));
  Rng rng(11);
  double best = kInf;
  std::vector<double> fitness;
  while (cma.evaluations() < max_evals && best > target) {
    const std::vector<Vector>& pop = cma.sample(rng);
    fitness.resize(pop.size());
    for (size_t i = 0; i < pop.size(); ++i) {
      fitness[i] = f(pop[i]);
      best = std::min(best, fitness[i]);
    }
    cma.update(fitness);
  }
  *evals = cma.evaluations();
  return best;
}

TEST(CmaEs, DefaultStrategyParametersFollowTheTutorial) {
  CmaEs cma(Vector::Zero(10), Vector::Constant(1, 0.5));
  EXPECT_EQ(cma.lambda(), 4 + static_cast<int>(std::floor(3 * std::log(10.0))));  // 10
  EXPECT_EQ(cma.mu(), 5);
  EXPECT_DOUBLE_EQ(cma.sigma(), 0.5);
  // A per-coordinate sigma: the mean step size with C = diag((sigma_i / mean)^2).
  Vector s(2);
  s << 1, 3;
  CmaEs scaled(Vector::Zero(2), s);
  EXPECT_DOUBLE_EQ(scaled.sigma(), 2);
  EXPECT_DOUBLE_EQ(scaled.covariance()(0, 0), 0.25);
  EXPECT_DOUBLE_EQ(scaled.covariance()(1, 1), 2.25);
}

TEST(CmaEs, SolvesTheTenDimensionalSphereToOneInTenBillion) {
  int64_t evals = 0;
  const double best = minimise(sphere, Vector::Ones(10), 0.5, 1e-10, 20000, &evals);
  EXPECT_LT(best, 1e-10);
  EXPECT_LT(evals, 3000) << "CMA-ES needs about 1500 evaluations on the 10-D sphere";
}

TEST(CmaEs, SolvesTheEightDimensionalRosenbrockFunction) {
  int64_t evals = 0;
  CmaEs probe(Vector::Zero(8), Vector::Constant(1, 0.5));
  const double best = minimise(rosenbrock, Vector::Zero(8), 0.5, 1e-8, 40000, &evals);
  EXPECT_LT(best, 1e-8) << "after " << evals << " evaluations";
}

// A policy with two parameters whose "return" the tests compute themselves.
class QuadraticPolicy : public ParameterizedPolicy {
 public:
  size_t size() const override { return 2; }
  Vector params() const override { return p; }
  void set_params(const Vector& v) override { p = v; }
  void act(double, const Observation&, Action* out) override { out->v = p; }
  Vector p = Vector::Zero(2);
};

double reward_of(const Vector& p) { return -(std::pow(p[0] - 1, 2) + std::pow(p[1] + 2, 2)); }

template <class Opt>
double optimise(Opt& opt, QuadraticPolicy& policy, int generations) {
  for (int g = 0; g < generations; ++g)
    for (size_t i = 0; i < opt.size(); ++i) opt.report(i, reward_of(opt.candidate(i)));
  return reward_of(policy.p);
}

TEST(CmaOptimizer, KeepsThePrototypeAtTheBestCandidateAndConverges) {
  QuadraticPolicy policy;
  auto opt = build_by_hand<Optimizer>("optimizer/cma", {{"policy", &policy}, {"sigma", Vector(Vector::Constant(1, 1.0))}});
  EXPECT_EQ(opt->size(), 6u);  // 4 + floor(3 ln 2)
  EXPECT_TRUE(opt->best().isZero());
  double best = -kInf;
  for (size_t i = 0; i < opt->size(); ++i) {
    const double r = reward_of(opt->candidate(i));
    best = std::max(best, r);
    opt->report(i, r);
    EXPECT_DOUBLE_EQ(reward_of(policy.p), best) << "the prototype holds the best candidate so far";
  }
  EXPECT_GT(optimise(*opt, policy, 60), -1e-6);
}

TEST(RwaOptimizer, ImprovesOnTheQuadratic) {
  QuadraticPolicy policy;
  auto opt = build_by_hand<Optimizer>("optimizer/rwa", {{"policy", &policy}, {"mu", int64_t(5)}, {"lambda", int64_t(10)},
                                                       {"sigma", Vector(Vector::Constant(1, 0.3))}});
  EXPECT_EQ(opt->size(), 10u);
  EXPECT_GT(optimise(*opt, policy, 100), -0.05);
}

TEST(BlackBoxAgent, ReportsTheSumOfEpisodesPerCandidateAndActsWithIt) {
  QuadraticPolicy policy;
  auto opt = build_by_hand<Optimizer>("optimizer/cma", {{"policy", &policy}});
  auto agent = build_by_hand<Agent>("agent/black_box", {{"episodes", int64_t(2)}, {"optimizer", opt.get()}});
  Observation obs;
  obs.v = Vector::Zero(1);
  Action a;
  const Vector first = opt->candidate(0), second = opt->candidate(1);
  agent->start(obs, &a);
  EXPECT_TRUE(a.v.isApprox(first));
  EXPECT_TRUE(policy.p.isZero()) << "outside the agent's calls the prototype holds the best parameters";
  agent->step(1, obs, 1.5, &a);
  agent->start(obs, &a);
  agent->step(1, obs, 2.0, &a);
  EXPECT_TRUE(a.v.isApprox(first));
  agent->start(obs, &a);  // candidate 0 is reported with 3.5 and candidate 1 starts
  EXPECT_TRUE(a.v.isApprox(second));
  EXPECT_TRUE(policy.p.isApprox(first)) << "candidate 0 is the best so far";
}

}  // namespace
}  // namespace grl::testing
