// Update rules of the representations on small examples, computed by hand or by an independent
// implementation in the test.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/projectors/sample.h"
#include "grl/representations/representation.h"
#include "support/test_util.h"

namespace grl {
namespace {

Vector vec(std::initializer_list<double> v) {
  Vector r(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) r[i++] = x;
  return r;
}

Projection dense(const Vector& v) {
  Projection p;
  p.set_dense(v.size());
  p.dense = v;
  return p;
}

Projection index(int64_t i) {
  Projection p;
  p.set_index(1);
  p.indices[0] = i;
  return p;
}

// ---------------------------------------------------------------------------------------------
// representation/llr

const char* kLlr =
    "projector:\n  type: projector/sample/ann\n  neighbors: 12\n  error_bound: 0\n  inputs: 2\n"
    "representation:\n  type: representation/llr\n  projector: projector\n  order: ORDER\n  ridge: 0.000000001\n";

std::unique_ptr<ConfigTree> llr(int order, const std::string& extra = "") {
  std::string yaml = kLlr;
  yaml.replace(yaml.find("ORDER"), 5, std::to_string(order));
  return testing::build(yaml + extra);
}

TEST(LlrRepresentation, FirstOrderReproducesALinearFunction) {
  auto tree = llr(1);
  auto* projector = tree->get<SampleProjector>("projector");
  auto* r = tree->get<Representation>("representation");
  Rng rng(1);
  Projection p;
  for (int i = 0; i < 100; ++i) {
    const Vector x = vec({rng.uniform(-1, 1), rng.uniform(-1, 1)});
    projector->project(x, &p);
    r->write(p, vec({2 * x[0] - 3 * x[1] + 1}), 1.0);
  }
  r->finalize();
  EXPECT_EQ(projector->samples(), 100u);
  for (const Vector& q : {vec({0.1, 0.2}), vec({-0.7, 0.9})}) {
    projector->project(q, &p);
    EXPECT_NEAR(r->value(p), 2 * q[0] - 3 * q[1] + 1, 1e-6);
  }
}

TEST(LlrRepresentation, ZerothOrderIsTheWeightedMeanOfTheNeighbours) {
  auto tree = llr(0);
  auto* projector = tree->get<SampleProjector>("projector");
  auto* r = tree->get<Representation>("representation");
  Rng rng(2);
  for (int i = 0; i < 50; ++i) projector->push(vec({rng.uniform(), rng.uniform()}), vec({rng.uniform(-5, 5)}));
  Projection p;
  projector->project(vec({0.5, 0.5}), &p);
  double mean = 0;
  for (size_t j = 0; j < p.indices.size(); ++j)
    mean += p.weights[j] * projector->sample_output(static_cast<size_t>(p.indices[j]))[0];
  EXPECT_NEAR(r->value(p), mean, 1e-12);
  // update(delta) moves the order-0 prediction by exactly delta.
  r->update(p, 0.75);
  EXPECT_NEAR(r->value(p), mean + 0.75, 1e-12);
}

TEST(LlrRepresentation, NominalOutputsAreAWeightedVoteAndOutputsAreClamped) {
  auto tree = testing::build(
      "projector:\n  type: projector/sample/ann\n  neighbors: 3\n  error_bound: 0\n  inputs: 1\n  locality: 1000\n"
      "representation:\n  type: representation/llr\n  projector: projector\n  order: 0\n  outputs: 2\n"
      "  output_nominals: [0, 1]\n  output_max: [0.5, 100]\n");
  auto* projector = tree->get<SampleProjector>("projector");
  auto* r = tree->get<Representation>("representation");
  projector->push(vec({0}), vec({1, 7}));
  projector->push(vec({0.1}), vec({2, 7}));
  projector->push(vec({0.2}), vec({3, 9}));
  Projection p;
  projector->project(vec({0.1}), &p);  // locality 1000: practically equal weights
  Vector out;
  r->read(p, &out);
  EXPECT_DOUBLE_EQ(out[0], 0.5);  // mean 2, clamped to 0.5
  EXPECT_DOUBLE_EQ(out[1], 7);    // vote: 7 has two thirds of the weight
}

TEST(LlrRepresentation, NominalInputsAreLeftOutOfTheRegression) {
  // y = x0 + 10 x1 at the corners of [0, 2] x [0, 1], nearly equal weights (large locality). With
  // x1 continuous the regression is exact at (1, 0); with x1 nominal only x0 is a regressor, and
  // the least-squares line through the four samples gives 1 + 5 at x0 = 1.
  for (const std::string nominals : {"[0, 0]", "[0, 1]"}) {
    auto tree = testing::build(
        "projector:\n  type: projector/sample/ann\n  neighbors: 4\n  error_bound: 0\n  inputs: 2\n  locality: 1000\n"
        "representation:\n  type: representation/llr\n  projector: projector\n  order: 1\n  ridge: 0\n  input_nominals: " +
        nominals + "\n");
    auto* projector = tree->get<SampleProjector>("projector");
    auto* r = tree->get<Representation>("representation");
    for (const Vector& x : {vec({0, 0}), vec({2, 0}), vec({0, 1}), vec({2, 1})}) projector->push(x, vec({x[0] + 10 * x[1]}));
    Projection p;
    projector->project(vec({1, 0}), &p);
    EXPECT_NEAR(r->value(p), nominals == "[0, 0]" ? 1 : 6, 1e-4) << nominals;
  }
}

TEST(LlrRepresentation, RefusesProjectionsWithoutQuery) {
  auto tree = llr(0);
  auto* r = tree->get<Representation>("representation");
  EXPECT_THROW(r->write(dense(vec({1, 2})), vec({1}), 1.0), ConfigError);
}

// ---------------------------------------------------------------------------------------------
// representation/parameterized/ann

// Independent forward pass of a 2-3-1 network from the flat parameter vector (row-major layers,
// bias last).
double net(const Vector& w, const Vector& x) {
  double y = w[9 + 3];
  for (int h = 0; h < 3; ++h) {
    const double z = w[h * 3 + 0] * x[0] + w[h * 3 + 1] * x[1] + w[h * 3 + 2];
    y += w[9 + h] / (1 + std::exp(-z));
  }
  return y;
}

Vector start_weights_for_index_test() {
  Vector w(13);
  for (int k = 0; k < 13; ++k) w[k] = 0.2 * std::cos(0.5 + k);
  return w;
}

std::unique_ptr<ConfigTree> ann(double eta) {
  return testing::build("representation:\n  type: representation/parameterized/ann\n  inputs: 2\n  outputs: 1\n"
                        "  hiddens: [3]\n  eta: " + std::to_string(eta) + "\n");
}

TEST(AnnRepresentation, ForwardPassMatchesAnIndependentImplementation) {
  auto tree = ann(0.5);
  auto* r = tree->get<ParameterizedRepresentation>("representation");
  ASSERT_EQ(r->size(), 13u);
  Vector w(13);
  for (int k = 0; k < 13; ++k) w[k] = 0.1 * (k - 6);
  r->set_params(w);
  EXPECT_EQ(r->params(), w);
  const Vector x = vec({0.3, -0.8});
  EXPECT_NEAR(r->value(dense(x)), net(w, x), 1e-14);
  // Initial weights are U(-0.01, 0.01).
  tree->get<Representation>("representation")->reset();
  EXPECT_LE(r->params().cwiseAbs().maxCoeff(), 0.01);
  EXPECT_GT(r->params().cwiseAbs().maxCoeff(), 0);
}

TEST(AnnRepresentation, IndexProjectionsAreReadAsSparseInputs) {
  auto tree = ann(0.5);
  auto* r = tree->get<ParameterizedRepresentation>("representation");
  const Vector w = start_weights_for_index_test();
  r->set_params(w);
  Projection p;
  p.set_weighted(1);
  p.indices[0] = 1;
  p.weights[0] = 0.7;
  EXPECT_NEAR(r->value(p), net(w, vec({0, 0.7})), 1e-14);
  p.set_index(1);
  p.indices[0] = 0;
  EXPECT_NEAR(r->value(p), net(w, vec({1, 0})), 1e-14);
}

// Numerical gradient of sum_i 1/2 (net(x_i) - t_i)^2.
Vector numerical_gradient(const Vector& w, const std::vector<Vector>& xs, const std::vector<double>& ts) {
  Vector g(w.size());
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    Vector a = w, b = w;
    a[k] += 1e-6;
    b[k] -= 1e-6;
    double ea = 0, eb = 0;
    for (size_t i = 0; i < xs.size(); ++i) {
      ea += 0.5 * std::pow(net(a, xs[i]) - ts[i], 2);
      eb += 0.5 * std::pow(net(b, xs[i]) - ts[i], 2);
    }
    g[k] = (ea - eb) / 2e-6;
  }
  return g;
}

Vector start_weights() {
  Vector w(13);
  for (int k = 0; k < 13; ++k) w[k] = 0.05 * std::sin(1.0 + k);
  return w;
}

const std::vector<Vector> kXs = {vec({0.1, 0.9}), vec({-0.5, 0.2}), vec({0.8, -0.3})};
const std::vector<double> kTs = {1.0, -0.5, 0.25};

TEST(AnnRepresentation, GradientDescentStepIsEtaTimesTheMeanGradient) {
  auto tree = ann(0.5);
  auto* r = tree->get<ParameterizedRepresentation>("representation");
  const Vector w = start_weights();
  r->set_params(w);
  for (size_t i = 0; i < kXs.size(); ++i) r->write(dense(kXs[i]), vec({kTs[i]}), 1.0);
  r->finalize();
  const Vector expected = w - 0.5 / 3 * numerical_gradient(w, kXs, kTs);
  EXPECT_LT((r->params() - expected).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(AnnRepresentation, RpropStepsAdaptToTheGradientSign) {
  auto tree = ann(0);
  auto* r = tree->get<ParameterizedRepresentation>("representation");
  const Vector w = start_weights();
  r->set_params(w);
  for (size_t i = 0; i < kXs.size(); ++i) r->write(dense(kXs[i]), vec({kTs[i]}), 1.0);
  r->finalize();
  const Vector g = numerical_gradient(w, kXs, kTs);
  const Vector w1 = r->params();
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    if (std::fabs(g[k]) < 1e-7) continue;
    EXPECT_NEAR(w1[k] - w[k], g[k] > 0 ? -0.1 : 0.1, 1e-12) << k;  // initial step 0.1
  }
  // Second step: x1.2 where the gradient kept its sign, x0.5 where it changed.
  for (size_t i = 0; i < kXs.size(); ++i) r->write(dense(kXs[i]), vec({kTs[i]}), 1.0);
  r->finalize();
  const Vector g1 = numerical_gradient(w1, kXs, kTs);
  const Vector w2 = r->params();
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    if (std::fabs(g[k]) < 1e-7 || std::fabs(g1[k]) < 1e-7) continue;
    const double step = g[k] * g1[k] > 0 ? 0.12 : 0.05;
    EXPECT_NEAR(w2[k] - w1[k], g1[k] > 0 ? -step : step, 1e-12) << k;
  }
}

TEST(AnnRepresentation, RmspropStepUsesTheRunningMeanSquare) {
  auto tree = ann(-0.01);
  auto* r = tree->get<ParameterizedRepresentation>("representation");
  const Vector w = start_weights();
  r->set_params(w);
  for (size_t i = 0; i < kXs.size(); ++i) r->write(dense(kXs[i]), vec({kTs[i]}), 1.0);
  r->finalize();
  const Vector g = numerical_gradient(w, kXs, kTs) / 3;
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const double expected = w[k] - 0.01 * g[k] / std::sqrt(0.1 * g[k] * g[k] + 1e-8);
    EXPECT_NEAR(r->params()[k], expected, 1e-6) << k;
  }
}

TEST(AnnRepresentation, UpdateTargetsTheCurrentOutputPlusDelta) {
  auto tree = ann(1.0);
  auto* r = tree->get<ParameterizedRepresentation>("representation");
  const Vector w = start_weights();
  r->set_params(w);
  const Vector x = vec({0.4, 0.4});
  r->update(dense(x), 0.3);
  r->finalize();
  const Vector expected = w - numerical_gradient(w, {x}, {net(w, x) + 0.3});
  EXPECT_LT((r->params() - expected).cwiseAbs().maxCoeff(), 1e-8);
}

// ---------------------------------------------------------------------------------------------
// representation/dictionary, additive, iterative

TEST(DictionaryRepresentation, StoresExactKeys) {
  auto tree = testing::build("representation:\n  type: representation/dictionary\n  outputs: 2\n");
  auto* r = tree->get<Representation>("representation");
  Vector out;
  r->read(index(3), &out);
  EXPECT_EQ(out, vec({0, 0}));
  r->write(index(3), vec({1, 2}), 1.0);
  r->write(index(4), vec({4, 4}), 0.5);
  r->read(index(3), &out);
  EXPECT_EQ(out, vec({1, 2}));
  r->read(index(4), &out);
  EXPECT_EQ(out, vec({2, 2}));
  r->update(index(3), 0.5);
  EXPECT_EQ(r->value(index(3)), 1.5);
  r->write(dense(vec({0.5, 1})), vec({7, 7}), 1.0);
  EXPECT_EQ(r->value(dense(vec({0.5, 1}))), 7);
  EXPECT_EQ(r->value(dense(vec({0.5, 1.0000001}))), 0);
  r->reset();
  EXPECT_EQ(r->value(index(3)), 0);
}

const char* kTwoTables =
    "t1:\n  type: representation/dictionary\n"
    "t2:\n  type: representation/dictionary\n"
    "representation:\n  type: representation/additive\n  representation1: t1\n  representation2: t2\n"
    "  learning: LEARNING\n";

std::unique_ptr<ConfigTree> additive(int learning) {
  std::string yaml = kTwoTables;
  yaml.replace(yaml.find("LEARNING"), 8, std::to_string(learning));
  return testing::build(yaml);
}

TEST(AdditiveRepresentation, ReadsTheSumAndLearnsTheResidual) {
  for (int learning : {0, 1, 2}) {
    auto tree = additive(learning);
    auto* t1 = tree->get<Representation>("t1");
    auto* t2 = tree->get<Representation>("t2");
    auto* r = tree->get<Representation>("representation");
    t1->write(index(0), vec({1}), 1.0);
    t2->write(index(0), vec({2}), 1.0);
    EXPECT_EQ(r->value(index(0)), 3);
    r->write(index(0), vec({7}), 1.0);  // the sum moves to the target
    EXPECT_DOUBLE_EQ(r->value(index(0)), 7) << learning;
    EXPECT_DOUBLE_EQ(t1->value(index(0)), learning == 0 ? 3 : learning == 1 ? 5 : 1);
    EXPECT_DOUBLE_EQ(t2->value(index(0)), learning == 0 ? 4 : learning == 1 ? 2 : 6);
    r->update(index(0), 2.0);
    EXPECT_DOUBLE_EQ(r->value(index(0)), 9);
  }
}

TEST(IterativeRepresentation, TrainsTheDownstreamRepresentationForEveryEpoch) {
  auto tree = testing::build(
      "table:\n  type: representation/dictionary\n"
      "representation:\n  type: representation/iterative\n  epochs: 3\n  representation: table\n");
  auto* r = tree->get<Representation>("representation");
  r->write(index(1), vec({8}), 0.5);
  EXPECT_EQ(r->value(index(1)), 0);  // nothing is learned before finalize
  r->finalize();
  EXPECT_DOUBLE_EQ(r->value(index(1)), 8 * (1 - 0.125));  // three epochs of alpha 0.5
  r->finalize();  // not cumulative: the batch was consumed
  EXPECT_DOUBLE_EQ(r->value(index(1)), 7);
}

TEST(IterativeRepresentation, CumulativeKeepsTheTrainingSet) {
  auto tree = testing::build(
      "table:\n  type: representation/dictionary\n"
      "representation:\n  type: representation/iterative\n  epochs: 1\n  cumulative: 1\n  representation: table\n");
  auto* r = tree->get<Representation>("representation");
  r->write(index(1), vec({8}), 0.5);
  r->finalize();
  r->finalize();
  EXPECT_DOUBLE_EQ(r->value(index(1)), 6);
}

TEST(IterativeRepresentation, WithAnnTrainsOneBatchStepPerEpoch) {
  auto tree = testing::build(
      "net:\n  type: representation/parameterized/ann\n  inputs: 2\n  hiddens: [3]\n  eta: 0.5\n"
      "representation:\n  type: representation/iterative\n  epochs: 2\n  representation: net\n");
  auto* n = tree->get<ParameterizedRepresentation>("net");
  auto* r = tree->get<Representation>("representation");
  Vector w = start_weights();
  n->set_params(w);
  for (size_t i = 0; i < kXs.size(); ++i) r->write(dense(kXs[i]), vec({kTs[i]}), 1.0);
  r->finalize();
  for (int epoch = 0; epoch < 2; ++epoch) w -= 0.5 / 3 * numerical_gradient(w, kXs, kTs);
  EXPECT_LT((n->params() - w).cwiseAbs().maxCoeff(), 1e-7);
}

}  // namespace
}  // namespace grl
