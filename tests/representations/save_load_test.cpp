// Save/load through walk, reset, and refusal of files written by another configuration, for every
// stateful approximator of this area.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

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

Configuration message(const std::string& action, const std::string& prefix) {
  return Configuration{{"action", action}, {"file", prefix}};
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const char* kAnn =
    "representation:\n  type: representation/parameterized/ann\n  inputs: 2\n  hiddens: [4]\n  eta: 0\n";

TEST(AnnRepresentation, SaveLoadRoundTripRestoresWeightsAndOptimizerState) {
  const std::string dir = testing::temp_dir("ann_save");
  auto a = testing::build(kAnn, 1);
  auto* ra = a->get<ParameterizedRepresentation>("representation");
  for (int i = 0; i < 3; ++i) {
    ra->write(dense(vec({0.1 * i, 0.5})), vec({1.0 * i}), 1.0);
    ra->finalize();
  }
  ra->walk(message("save", dir + "/run-"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/run-" + ra->file_suffix() + ".dat"));

  auto b = testing::build(kAnn, 2);  // another seed: other initial weights
  auto* rb = b->get<ParameterizedRepresentation>("representation");
  EXPECT_NE(ra->params(), rb->params());
  rb->walk(message("load", dir + "/run-"));
  EXPECT_EQ(ra->params(), rb->params());
  // The RPROP steps came along: the next batch step is the same in both.
  for (auto* r : {ra, rb}) {
    r->write(dense(vec({0.3, 0.3})), vec({2}), 1.0);
    r->finalize();
  }
  EXPECT_EQ(ra->params(), rb->params());

  // Reset re-initialises.
  rb->reset();
  EXPECT_LE(rb->params().cwiseAbs().maxCoeff(), 0.01);
}

TEST(AnnRepresentation, RefusesAFileFromAnotherConfiguration) {
  const std::string dir = testing::temp_dir("ann_refuse");
  auto a = testing::build(kAnn);
  a->get<Configurable>("representation")->walk(message("save", dir + "/x-"));
  std::string other = kAnn;
  other.replace(other.find("[4]"), 3, "[5]");
  auto b = testing::build(other);
  auto* rb = b->get<ParameterizedRepresentation>("representation");
  const Vector before = rb->params();
  const std::string error = error_of([&] { rb->walk(message("load", dir + "/x-")); });
  EXPECT_NE(error.find("another configuration"), std::string::npos) << error;
  EXPECT_EQ(rb->params(), before);
  // A truncated file is refused too.
  const std::string file = dir + "/x-" + rb->file_suffix() + ".dat";
  std::filesystem::resize_file(file, std::filesystem::file_size(file) - 8);
  auto c = testing::build(kAnn);
  EXPECT_NE(error_of([&] { c->get<Configurable>("representation")->walk(message("load", dir + "/x-")); }).find("truncated"),
            std::string::npos);
}

TEST(DictionaryRepresentation, SaveLoadRoundTrip) {
  const std::string dir = testing::temp_dir("dict_save");
  const std::string yaml = "representation:\n  type: representation/dictionary\n  outputs: 2\n";
  auto a = testing::build(yaml);
  auto* ra = a->get<Representation>("representation");
  ra->write(dense(vec({1, 2})), vec({3, 4}), 1.0);
  Projection idx;
  idx.set_weighted(2);
  idx.indices = {4, 9};
  idx.weights = {0.25, 0.75};
  ra->write(idx, vec({-1, 1}), 1.0);
  ra->walk(message("save", dir + "/d-"));
  auto b = testing::build(yaml);
  auto* rb = b->get<Representation>("representation");
  rb->walk(message("load", dir + "/d-"));
  Vector out;
  rb->read(dense(vec({1, 2})), &out);
  EXPECT_EQ(out, vec({3, 4}));
  rb->read(idx, &out);
  EXPECT_EQ(out, vec({-1, 1}));
  auto c = testing::build("representation:\n  type: representation/dictionary\n  outputs: 3\n");
  EXPECT_NE(error_of([&] { c->get<Configurable>("representation")->walk(message("load", dir + "/d-")); })
                .find("another configuration"),
            std::string::npos);
}

const char* kLlr =
    "experiment:\n  projector:\n    type: projector/sample/TYPE\n    inputs: 1\n"
    "  representation:\n    type: representation/llr\n    projector: experiment/projector\n    order: 0\n";

std::string llr_yaml(const std::string& type) {
  std::string y = kLlr;
  y.replace(y.find("TYPE"), 4, type);
  return y;
}

TEST(LlrRepresentation, SamplesAreSavedAndLoadedByTheProjectorThroughWalk) {
  for (const std::string type : {"ann", "ertree"}) {
    const std::string dir = testing::temp_dir("llr_save_" + type);
    auto a = testing::build(llr_yaml(type));
    auto* pa = a->get<SampleProjector>("experiment/projector");
    auto* ra = a->get<Representation>("experiment/representation");
    Projection p;
    for (int i = 0; i < 30; ++i) {
      pa->project(vec({0.1 * i}), &p);
      ra->write(p, vec({i * 1.0}), 1.0);
    }
    ra->finalize();
    // Walking the representation reaches its projector (a parameter reference).
    ra->walk(message("save", dir + "/s-"));
    auto b = testing::build(llr_yaml(type));
    auto* pb = b->get<SampleProjector>("experiment/projector");
    auto* rb = b->get<Representation>("experiment/representation");
    rb->walk(message("load", dir + "/s-"));
    ASSERT_EQ(pb->samples(), 30u) << type;
    for (size_t i = 0; i < 30; ++i) {
      EXPECT_EQ(pb->sample_input(i), pa->sample_input(i));
      EXPECT_EQ(pb->sample_output(i), pa->sample_output(i));
    }
    if (type == "ertree") rb->finalize();  // the forest is rebuilt from the loaded samples
    Projection q;
    pb->project(vec({1.05}), &q);
    pa->project(vec({1.05}), &p);
    if (type == "ann") {
      EXPECT_EQ(p, q);
    }
    EXPECT_GT(rb->value(q), 5);
    EXPECT_LT(rb->value(q), 16);
    // Reset (walked from the experiment node) empties the store.
    b->get<Configurable>("experiment/representation")->reset();
    EXPECT_EQ(pb->samples(), 0u);
    // Another store size is another configuration.
    std::string other = llr_yaml(type);
    other.replace(other.find("inputs: 1"), 9, "inputs: 1\n    samples: 77");
    auto c = testing::build(other);
    EXPECT_NE(error_of([&] { c->get<Configurable>("experiment/representation")->walk(message("load", dir + "/s-")); })
                  .find("another configuration"),
              std::string::npos);
  }
}

TEST(IterativeRepresentation, SavesItsTrainingSetAndTheDownstreamItsOwnState) {
  const std::string dir = testing::temp_dir("iter_save");
  const std::string yaml =
      "table:\n  type: representation/dictionary\n"
      "representation:\n  type: representation/iterative\n  cumulative: 1\n  representation: table\n";
  auto a = testing::build(yaml);
  auto* ra = a->get<Representation>("representation");
  ra->write(dense(vec({1})), vec({4}), 0.5);
  ra->finalize();
  ra->walk(message("save", dir + "/i-"));
  auto b = testing::build(yaml);
  auto* rb = b->get<Representation>("representation");
  rb->walk(message("load", dir + "/i-"));
  EXPECT_EQ(rb->value(dense(vec({1}))), 2);  // the table's entry
  rb->finalize();                           // and the kept example trains it once more
  EXPECT_EQ(rb->value(dense(vec({1}))), 3);
}

// representation/additive holds no state of its own: save, load and reset reach both
// sub-representations through walk.
TEST(AdditiveRepresentation, SaveLoadAndResetReachBothParts) {
  const std::string dir = testing::temp_dir("additive_save");
  const std::string yaml =
      "representation:\n  type: representation/additive\n"
      "  representation1:\n    type: representation/parameterized/linear\n    memory: 8\n"
      "    init_min: [0]\n    init_max: [0]\n"
      "  representation2:\n    type: representation/parameterized/linear\n    memory: 8\n"
      "    init_min: [0]\n    init_max: [0]\n";
  Projection p;
  p.set_index(1);
  p.indices[0] = 3;
  auto a = testing::build(yaml);
  auto* ra = a->get<Representation>("representation");
  ra->update(p, 2.0);  // both learn: each part takes half of the correction
  const double v1 = a->get<Representation>("representation/representation1")->value(p);
  const double v2 = a->get<Representation>("representation/representation2")->value(p);
  ASSERT_NEAR(v1, 1.0, 1e-12);
  ASSERT_NEAR(v2, 1.0, 1e-12);
  ra->walk(message("save", dir + "/a-"));

  auto b = testing::build(yaml);
  auto* rb = b->get<Representation>("representation");
  EXPECT_EQ(rb->value(p), 0);
  rb->walk(message("load", dir + "/a-"));
  EXPECT_EQ(b->get<Representation>("representation/representation1")->value(p), v1);
  EXPECT_EQ(b->get<Representation>("representation/representation2")->value(p), v2);
  EXPECT_EQ(rb->value(p), v1 + v2);

  rb->reset();
  EXPECT_EQ(rb->value(p), 0);
}

}  // namespace
}  // namespace grl
