// predictor/fqi and predictor/mbfqi on a tabular chain: s0 --a1--> s1 --a1--> absorbing (reward
// 1); a0 returns to s0 with reward 0. With gamma 0.9 the fixed point is Q(1,1) = 1,
// Q(0,1) = 0.9, Q(0,0) = Q(1,0) = 0.81.
#include <gtest/gtest.h>

#include "predictors/chain_mdp.h"

namespace grl::testing {
namespace {

std::string fqi_yaml(const std::string& extra) {
  return chain_yaml() + rep("q") + "fqi: {type: predictor/fqi, gamma: 0.9, discretizer: actions, projector: pair, representation: q, " +
         extra + "}\n";
}

void feed(Predictor* p) {
  p->update(transition(0, {1}, 0, 1, {1}));
  p->update(transition(1, {1}, 1, 2, {}, true));
  p->update(transition(0, {0}, 0, 0, {0}));
  p->update(transition(1, {0}, 0, 0, {0}));
}

double q(ConfigTree& tree, double s, double a) {
  Projection p;
  tree.get<Projector>("pair")->project(vec({s, a}), &p);
  return tree.get<Representation>("q")->value(p);
}

TEST(Fqi, RebuildReachesTheFixedPointOfTheStoredTransitions) {
  auto tree = build(fqi_yaml("iterations: 10, reset_strategy: iteration, macro_batch_size: 1"));
  auto* fqi = tree->get<Predictor>("fqi");
  feed(fqi);
  EXPECT_DOUBLE_EQ(q(*tree, 1, 1), 0) << "nothing is learned before the batch ends";
  fqi->finalize();
  EXPECT_NEAR(q(*tree, 1, 1), 1, 1e-12);
  EXPECT_NEAR(q(*tree, 0, 1), 0.9, 1e-12);
  EXPECT_NEAR(q(*tree, 0, 0), 0.81, 1e-12);
  EXPECT_NEAR(q(*tree, 1, 0), 0.81, 1e-12);
}

TEST(Fqi, OneIterationIsOneBackup) {
  auto tree = build(fqi_yaml("iterations: 1, reset_strategy: never, macro_batch_size: 1"));
  auto* fqi = tree->get<Predictor>("fqi");
  feed(fqi);
  fqi->finalize();
  EXPECT_NEAR(q(*tree, 1, 1), 1, 1e-12);
  EXPECT_NEAR(q(*tree, 0, 1), 0, 1e-12);
  fqi->finalize();  // a second batch: one more backup
  EXPECT_NEAR(q(*tree, 0, 1), 0.9, 1e-12);
}

TEST(Fqi, MacroBatchSizeDelaysTheRebuild) {
  auto tree = build(fqi_yaml("iterations: 10, macro_batch_size: 2"));
  auto* fqi = tree->get<Predictor>("fqi");
  feed(fqi);
  fqi->finalize();
  EXPECT_DOUBLE_EQ(q(*tree, 1, 1), 0);
  fqi->finalize();
  EXPECT_NEAR(q(*tree, 1, 1), 1, 1e-12);
}

TEST(Fqi, SavesAndLoadsItsTransitions) {
  const std::string dir = temp_dir("fqi");
  auto tree = build(fqi_yaml("iterations: 10"));
  feed(tree->get<Predictor>("fqi"));
  tree->get<Predictor>("fqi")->walk(Configuration{{"action", std::string("save")}, {"file", dir + "/q-"}});
  auto other = build(fqi_yaml("iterations: 10"));
  auto* fqi = other->get<Predictor>("fqi");
  fqi->walk(Configuration{{"action", std::string("load")}, {"file", dir + "/q-"}});
  fqi->finalize();
  EXPECT_NEAR(q(*other, 0, 0), 0.81, 1e-12);
}

TEST(Mbfqi, MinibatchesOfTheStoreConvergeToTheFixedPoint) {
  auto tree = build(chain_yaml() + rep("q") +
                    "fqi: {type: predictor/mbfqi, gamma: 0.9, minibatch_size: 4, update_interval: 5, discretizer: actions, "
                    "projector: pair, representation: q}\n");
  auto* fqi = tree->get<Predictor>("fqi");
  for (int i = 0; i < 200; ++i) feed(fqi);
  EXPECT_NEAR(q(*tree, 1, 1), 1, 1e-9);
  EXPECT_NEAR(q(*tree, 0, 1), 0.9, 1e-9);
  EXPECT_NEAR(q(*tree, 0, 0), 0.81, 1e-9);
}

}  // namespace
}  // namespace grl::testing
