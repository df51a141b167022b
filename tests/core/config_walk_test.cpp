// walk(): messages reach every object of a subtree once, children first; reset re-seeds the random
// streams; save/load of the linear representation round-trips and refuses foreign files.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/probe.h"
#include "grl/representations/representation.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

constexpr const char* kProbes = R"(
shared: {type: testing/probe}
p:
  type: testing/probe
  generator: {type: random_generator/uniform}
  parts:
    - shared
    - type: testing/probe
      parts: [shared]
)";

TEST(ConfigWalk, MessageReachesEveryObjectOnceChildrenFirst) {
  auto tree = build(kProbes);
  Probe::delivery_order().clear();
  tree->find("p")->walk(Configuration{{"action", std::string("custom")}});
  const std::vector<std::string> order = Probe::delivery_order();
  // 'shared' is referenced twice but receives the message once, before its users.
  ASSERT_EQ(order.size(), 3u);
  EXPECT_EQ(order[0], "shared");
  EXPECT_EQ(order[1], "p/parts/1");
  EXPECT_EQ(order[2], "p");
  EXPECT_EQ(tree->get<Probe>("shared")->messages, std::vector<std::string>{"custom"});
  EXPECT_EQ(tree->get<Probe>("p")->messages, std::vector<std::string>{"custom"});
}

TEST(ConfigWalk, OnlineParametersChangeOthersAreIgnored) {
  auto tree = build(kProbes);
  auto* p = tree->get<Probe>("p");
  p->walk(Configuration{{"ratio", 0.25}, {"count", int64_t{7}}});
  EXPECT_EQ(p->ratio, 0.25);
  EXPECT_EQ(p->configuration().get<double>("ratio"), 0.25);
  EXPECT_EQ(p->configuration().get<int>("count"), 1);  // not online: unchanged
  EXPECT_EQ(tree->get<Probe>("shared")->ratio, 0.25);
}

std::vector<double> draw(RandomGenerator* g, int n) {
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(g->get());
  return out;
}

TEST(ConfigWalk, ResetReseedsTheRandomStreamsPerRun) {
  auto tree = build(kProbes, 11);
  auto* p = tree->get<Probe>("p");
  RandomGenerator* g = p->generator;
  const std::vector<double> initial = draw(g, 5);
  p->reset(0);
  EXPECT_EQ(draw(g, 5), initial);  // run 0 starts where construction started
  p->reset(1);
  const std::vector<double> run1 = draw(g, 5);
  EXPECT_NE(run1, initial);
  draw(g, 3);
  p->reset(1);
  EXPECT_EQ(draw(g, 5), run1);
  EXPECT_EQ(g->run(), 1);

  // Another tree with the same seed gives the same numbers; another seed different ones.
  auto same = build(kProbes, 11);
  same->find("p")->reset(1);
  EXPECT_EQ(draw(same->get<Probe>("p")->generator, 5), run1);
  auto other = build(kProbes, 12);
  other->find("p")->reset(1);
  EXPECT_NE(draw(other->get<Probe>("p")->generator, 5), run1);
}

TEST(ConfigWalk, StreamsDependOnTheObjectPathNotOnOtherObjects) {
  auto one = build("g: {type: random_generator/uniform}", 5);
  auto two =
      build("before: {type: random_generator/normal}\ng: {type: random_generator/uniform}", 5);
  auto renamed = build("h: {type: random_generator/uniform}", 5);
  const std::vector<double> a = draw(one->get<RandomGenerator>("g"), 4);
  EXPECT_EQ(draw(two->get<RandomGenerator>("g"), 4), a);
  EXPECT_NE(draw(renamed->get<RandomGenerator>("h"), 4), a);
}

// A linear representation and a projection onto a few of its features.
std::string linear(int64_t memory) {
  return "rep:\n  type: representation/parameterized/linear\n  memory: " + std::to_string(memory) +
         "\n  outputs: 1\n  init_min: [-1]\n  init_max: [1]\n";
}

Projection features(std::initializer_list<int64_t> indices) {
  Projection p;
  p.set_index(indices.size());
  size_t i = 0;
  for (int64_t k : indices) p.indices[i++] = k;
  return p;
}

void check_save_load_round_trip(int64_t memory) {
  SCOPED_TRACE("memory " + std::to_string(memory));
  const std::string dir = temp_dir("save_load_" + std::to_string(memory));
  auto tree = build(linear(memory), 3);
  auto* rep = tree->get<ParameterizedRepresentation>("rep");
  ASSERT_NE(rep, nullptr);
  const Projection a = features({1, 5, memory - 1}), b = features({2, 5});
  rep->update(a, 0.75);
  rep->update(b, -0.5);
  const double va = rep->value(a), vb = rep->value(b), vc = rep->value(features({7}));

  rep->walk(Configuration{{"action", std::string("save")}, {"file", dir + "/policy-"}});
  const std::string file = dir + "/policy-_rep.dat";
  ASSERT_TRUE(std::filesystem::exists(file)) << file;

  rep->reset(1);  // new run: new random initial weights, learning forgotten
  EXPECT_NE(rep->value(a), va);
  rep->walk(Configuration{{"action", std::string("load")}, {"file", dir + "/policy-"}});
  EXPECT_EQ(rep->value(a), va);
  EXPECT_EQ(rep->value(b), vb);
  EXPECT_EQ(rep->value(features({7})), vc);  // untouched features too

  // A fresh tree of the same configuration loads it as well.
  auto fresh = build(linear(memory), 9);
  auto* rep2 = fresh->get<ParameterizedRepresentation>("rep");
  rep2->walk(Configuration{{"action", std::string("load")}, {"file", dir + "/policy-"}});
  EXPECT_EQ(rep2->value(a), va);
  EXPECT_EQ(rep2->value(b), vb);

  // A representation of another size refuses the file.
  auto foreign = build(linear(memory * 2), 3);
  try {
    foreign->find("rep")->walk(
        Configuration{{"action", std::string("load")}, {"file", dir + "/policy-"}});
    ADD_FAILURE() << "loading a file of another configuration succeeded";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(contains(m, "rep")) << m;
    EXPECT_TRUE(contains(m, file)) << m;
    EXPECT_TRUE(contains(m, "another configuration")) << m;
  }
}

TEST(ConfigWalk, SaveAndLoadOfALinearRepresentationRoundTrip) {
  check_save_load_round_trip(64);                // dense parameters
  check_save_load_round_trip(int64_t{1} << 22);  // sparse parameters
}

TEST(ConfigWalk, LoadingAMissingFileIsAnErrorNamingIt) {
  const std::string dir = temp_dir("load_missing");
  auto tree = build(linear(16));
  try {
    tree->find("rep")->walk(
        Configuration{{"action", std::string("load")}, {"file", dir + "/none-"}});
    ADD_FAILURE() << "loading a missing file succeeded";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(contains(e.what(), dir + "/none-_rep.dat")) << e.what();
  }
}

}  // namespace
}  // namespace grl::testing
