// The actor-critic predictors on the chain, against values computed by hand. The actor has one
// output (a one-dimensional action); its tiles are those of the state.
#include "chain_mdp.h"

namespace grl::testing {
namespace {

std::string action_ac(const std::string& method, double lambda = 0, const std::string& extra = "") {
  return rep("v") + rep("u") + R"(
predictor:
  type: predictor/ac/action
  alpha: 0.5
  beta: 0.25
  gamma: 0.9
  lambda: )" +
         std::to_string(lambda) + R"(
  update_method: )" +
         method + R"(
  critic_projector: state
  critic_representation: v
  critic_trace: {type: trace/enumerated/replacing}
  actor_projector: state
  actor_representation: u
)" + extra;
}

void fill_critic(Chain& c) {
  c.set_v("v", 0, 1);
  c.set_v("v", 1, 2);
  c.set_v("u", 0, 0.5);
}

TEST(ActionAcPredictor, ProportionalActorMovesByDeltaTimesExploration) {
  Chain c(action_ac("proportional"));
  c.expect_distinct_tiles();
  fill_critic(c);
  Predictor& p = c.predictor();
  p.finalize();
  // delta = 1 + 0.9*2 - 1 = 1.8 (returned, before the critic update); du = 1.8 * (1.5 - 0.5)
  EXPECT_NEAR(p.criticize(transition(0, {1.5}, 1, 1, {0})), 1.8, 1e-12);
  EXPECT_NEAR(c.v("v", 0), 1 + 0.5 * 1.8, 1e-12);
  EXPECT_NEAR(c.v("u", 0), 0.5 + 0.25 * 1.8, 1e-12);
  // negative delta moves the actor away from the executed action: delta = 0.9*0 - 2 = -2
  p.update(transition(1, {1}, 0, 2, {0}));
  EXPECT_NEAR(c.v("u", 1), 0 + 0.25 * -2 * (1 - 0), 1e-12);
}

TEST(ActionAcPredictor, StepLimitClipsTheActorStep) {
  Chain c(action_ac("proportional", 0, "  step_limit: [1]\n"));
  fill_critic(c);
  Predictor& p = c.predictor();
  p.update(transition(0, {1.5}, 1, 1, {0}));  // du = 1.8 clipped to 1
  EXPECT_NEAR(c.v("u", 0), 0.5 + 0.25 * 1, 1e-12);
}

TEST(ActionAcPredictor, CaclaMovesTowardsTheActionOnlyAfterAPositiveDelta) {
  Chain c(action_ac("cacla"));
  fill_critic(c);
  Predictor& p = c.predictor();
  p.update(transition(0, {1.5}, 1, 1, {0}));  // delta 1.8 > 0: du = 1.5 - 0.5 (not scaled)
  EXPECT_NEAR(c.v("u", 0), 0.5 + 0.25 * 1.0, 1e-12);
  c.set_v("u", 1, 0.2);
  p.update(transition(1, {1}, 0, 2, {0}));  // delta = -2: no actor update
  EXPECT_NEAR(c.v("u", 1), 0.2, 1e-12);
  EXPECT_NEAR(c.v("v", 1), 2 - 1, 1e-12);
}

TEST(ActionAcPredictor, EpisodeStartClearsTheCriticTrace) {
  // The reference keeps the critic trace across episodes; here finalize() clears it.
  Chain c(action_ac("proportional", 0.5));
  Predictor& p = c.predictor();
  p.finalize();
  p.update(transition(0, {0}, 0, 1, {0}));  // delta 0; state 0 enters the critic trace
  p.finalize();
  p.update(transition(1, {0}, 1, 2, {0}));  // delta 1
  EXPECT_NEAR(c.v("v", 1), 0.5, 1e-12);
  EXPECT_EQ(c.v("v", 0), 0.0);
  // Without the episode boundary the trace would have reached state 0.
  Chain d(action_ac("proportional", 0.5));
  Predictor& q = d.predictor();
  q.update(transition(0, {0}, 0, 1, {0}));
  q.update(transition(1, {0}, 1, 2, {0}));
  EXPECT_NEAR(d.v("v", 0), 0.5 * 0.45, 1e-12);
}

TEST(ActionAcPredictor, ActorTraceSpreadsTheStepOverRecentStates) {
  Chain c(action_ac("proportional", 0.5, "  actor_trace: {type: trace/enumerated/replacing}\n"));
  Predictor& p = c.predictor();
  p.finalize();
  p.update(transition(0, {0}, 0, 1, {0}));  // delta 0: no change, 0 enters both traces
  p.update(transition(1, {2}, 1, 2, {0}));  // delta 1, du = 1 * (2 - 0)
  EXPECT_NEAR(c.v("u", 1), 0.25 * 2, 1e-12);
  EXPECT_NEAR(c.v("u", 0), 0.25 * 2 * 0.45, 1e-12);
}

TEST(ProbabilityAcPredictor, PreferenceOfTheNearestDiscreteActionMovesByBetaDelta) {
  Chain c(rep("v") + rep("pref") + R"(
predictor:
  type: predictor/ac/probability
  alpha: 0.5
  beta: 0.1
  gamma: 0.9
  lambda: 0
  critic_projector: state
  critic_representation: v
  actor_projector: pair
  actor_representation: pref
  discretizer: actions
)");
  c.expect_distinct_tiles();
  c.set_v("v", 0, 1);
  c.set_v("v", 1, 2);
  Predictor& p = c.predictor();
  // delta = 1.8; the executed 0.8 is discrete action 1
  EXPECT_NEAR(p.criticize(transition(0, {0.8}, 1, 1, {0})), 1.8, 1e-12);
  EXPECT_NEAR(c.v("v", 0), 1.9, 1e-12);
  EXPECT_NEAR(c.q("pref", 0, 1), 0.1 * 1.8, 1e-12);
  EXPECT_EQ(c.q("pref", 0, 0), 0.0);
}

std::string q_ac(double kappa) {
  return rep("q") + rep("u") + R"(
predictor:
  type: predictor/ac/q
  alpha: 0.5
  beta: 0.25
  gamma: 0.9
  lambda: 0
  kappa: )" +
         std::to_string(kappa) + R"(
  critic_projector: pair
  critic_representation: q
  actor_projector: state
  actor_representation: u
)";
}

void fill_q(Chain& c) {
  c.set_v("u", 0, 0.5);       // u(0) = 0.5: tile (0, 0)
  c.set_q("q", 0, 1.5, 1);    // Q(0, a = 1.5): tile (0, 1)
  c.set_q("q", 0, 0.5, 0.8);  // Q(0, u)
  c.set_q("q", 1, 2, 2);      // Q(1, a' = 2)
}

TEST(QAcPredictor, SarsaCriticAndCritiqueAgainstTheActorsAction) {
  Chain c(q_ac(1));
  fill_q(c);
  Predictor& p = c.predictor();
  // y = 1 + 0.9 * Q(1, 2) = 2.8; Q(0, 1.5) += 0.5 (2.8 - 1); critique = y - Q(0, u) = 2.0
  EXPECT_NEAR(p.criticize(transition(0, {1.5}, 1, 1, {2})), 2.0, 1e-12);
  EXPECT_NEAR(c.q("q", 0, 1.5), 1.9, 1e-12);
  EXPECT_NEAR(c.v("u", 0), 0.5 + 0.25 * 2.0 * (1.5 - 0.5), 1e-12);
}

TEST(QAcPredictor, KappaScalesTheAdvantageOverTheActorsAction) {
  Chain c(q_ac(0.5));
  fill_q(c);
  Predictor& p = c.predictor();
  // y = Q(0,u) + (2.8 - Q(0,u)) / 0.5 = 0.8 + 4 = 4.8
  EXPECT_NEAR(p.criticize(transition(0, {1.5}, 1, 1, {2})), 4.0, 1e-12);
  EXPECT_NEAR(c.q("q", 0, 1.5), 1 + 0.5 * 3.8, 1e-12);
}

TEST(QAcPredictor, CritiqueReadsQOfTheActorsActionAfterTheCriticUpdate) {
  Chain c(q_ac(1));
  c.set_v("u", 0, 1.2);  // the actor's action shares the executed action's tile
  c.set_q("q", 0, 1.5, 1);
  Predictor& p = c.predictor();
  // y = 1 (absorbing); Q(0, 1.5) = Q(0, 1.2) += 0.5 * (1 - 1) = 0 -> critique 0
  EXPECT_NEAR(p.criticize(transition(0, {1.5}, 1, 1, {}, true)), 0.0, 1e-12);
  // y = 3: Q += 0.5 * 2 = 2 (now 2); critique = 3 - 2 = 1, not 3 - 1
  EXPECT_NEAR(p.criticize(transition(0, {1.5}, 3, 1, {}, true)), 1.0, 1e-12);
}

TEST(QvAcPredictor, AdvantageCriticLearnsTheTdErrorAndJudgesAgainstTheActor) {
  Chain c(rep("q") + rep("v") + rep("u") + R"(
predictor:
  type: predictor/ac/qv
  alpha: 0.5
  beta_v: 0.25
  beta_a: 0.25
  gamma: 0.9
  lambda: 0
  critic_q_projector: pair
  critic_q_representation: q
  critic_v_projector: state
  critic_v_representation: v
  actor_projector: state
  actor_representation: u
)");
  c.set_v("v", 0, 1);
  c.set_v("v", 1, 2);
  c.set_v("u", 0, 0.5);
  c.set_q("q", 0, 1.5, 0.3);
  c.set_q("q", 0, 0.5, 0.1);
  Predictor& p = c.predictor();
  // delta = 1 + 1.8 - 1 = 1.8; V(0) += 0.25*1.8; A(0,1.5) += 0.5*(1.8 - 0.3) = 1.05;
  // critique = 1.05 - A(0, u) = 0.95; u += 0.25 * 0.95 * (1.5 - 0.5)
  EXPECT_NEAR(p.criticize(transition(0, {1.5}, 1, 1, {0})), 0.95, 1e-12);
  EXPECT_NEAR(c.v("v", 0), 1.45, 1e-12);
  EXPECT_NEAR(c.q("q", 0, 1.5), 1.05, 1e-12);
  EXPECT_NEAR(c.v("u", 0), 0.5 + 0.25 * 0.95, 1e-12);
}

TEST(DpgPredictor, CopdacQUpdatesActorAdvantageModelAndCritic) {
  Chain c(rep("v") + rep("g") + rep("mu") + R"(
predictor:
  type: predictor/dpg
  alpha: 0.5
  beta_v: 0.25
  beta_a: 0.1
  gamma: 0.9
  lambda: 0
  projector: state
  critic_representation: v
  advantage_representation: g
  actor_representation: mu
)");
  c.set_v("v", 0, 1);
  c.set_v("v", 1, 2);
  c.set_v("g", 0, 0.4);
  c.set_v("mu", 0, 0.5);
  Predictor& p = c.predictor();
  // delta = 1 + 0.9*2 - 1 - (1.5 - 0.5)*0.4 = 1.4
  EXPECT_NEAR(p.criticize(transition(0, {1.5}, 1, 1, {0})), 1.4, 1e-12);
  EXPECT_NEAR(c.v("mu", 0), 0.5 + 0.1 * 0.4, 1e-12);  // actor follows g (the old one)
  EXPECT_NEAR(c.v("g", 0), 0.4 + 0.5 * 1.4 * 1.0, 1e-12);
  EXPECT_NEAR(c.v("v", 0), 1 + 0.25 * 1.4, 1e-12);
}

TEST(MultiPredictor, BothPredictorsLearnFromEveryTransition) {
  Chain c(rep("v1") + rep("v2") + R"(
predictor:
  type: predictor/multi
  predictor1: {type: predictor/td, alpha: 0.5, gamma: 0.9, lambda: 0.5, projector: state, representation: v1, trace: {type: trace/enumerated/replacing}}
  predictor2: {type: predictor/td, alpha: 0.25, gamma: 0.9, lambda: 0, projector: state, representation: v2}
)");
  Predictor& p = c.predictor();
  p.finalize();
  EXPECT_NEAR(p.criticize(transition(0, {0}, 1, 1, {0})), 1.0, 1e-12);  // predictor1's delta
  p.finalize();                                                         // clears predictor1's trace
  p.update(transition(1, {0}, 2, 2, {0}));
  EXPECT_NEAR(c.v("v1", 0), 0.5, 1e-12);
  EXPECT_NEAR(c.v("v1", 1), 1.0, 1e-12);
  EXPECT_NEAR(c.v("v2", 0), 0.25, 1e-12);
  EXPECT_NEAR(c.v("v2", 1), 0.5, 1e-12);
}

}  // namespace
}  // namespace grl::testing
