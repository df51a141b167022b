// Projection and representation read/update allocate nothing per call once their buffers are
// warm: counted by replacing the global operator new for this test binary.
#include <gtest/gtest.h>

#include <cstddef>

#include "grl/projectors/sample.h"
#include "grl/representations/representation.h"
#include "support/alloc_counter.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::allocations_of;

Vector vec(std::initializer_list<double> v) {
  Vector r(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) r[i++] = x;
  return r;
}

TEST(Allocation, TheCounterSeesAllocations) {
  if (!testing::allocation_counting_available()) GTEST_SKIP() << "no malloc counting in this build";
  std::vector<Vector> sink;
  sink.reserve(3);
  EXPECT_EQ(allocations_of([&] { sink.emplace_back(5); }), 1u);
}

TEST(Allocation, ProjectorsDoNotAllocatePerProjection) {
  const std::vector<std::string> projectors = {
      "type: projector/fourier\n  input_min: [0, 0, 0]\n  input_max: [1, 1, 1]\n  order: 3\n",
      "type: projector/rbf\n  input_min: [0, 0, 0]\n  input_max: [1, 1, 1]\n  steps: [5, 5, 5]\n",
      "type: projector/rbf/gauss\n  input_min: [0, 0, 0]\n  input_max: [1, 1, 1]\n  steps: [5, 5, 5]\n",
      "type: projector/monomial\n  operating_input: [0, 0, 0]\n  degree: 3\n",
      "type: projector/identity\n",
      "type: projector/grid/index\n  discretizer:\n    type: discretizer/uniform\n    min: [0, 0, 0]\n"
      "    max: [1, 1, 1]\n    steps: [3, 3, 3]\n",
      "type: projector/pre/peaked\n  peaking: [1, 1, 1]\n  input_min: [0, 0, 0]\n  input_max: [1, 1, 1]\n"
      "  projector:\n    type: projector/fourier\n    input_min: [0, 0, 0]\n    input_max: [1, 1, 1]\n",
      "type: projector/multi\n  projector1:\n    type: projector/rbf\n    input_min: [0, 0, 0]\n"
      "    input_max: [1, 1, 1]\n    steps: [3, 3, 3]\n  projector2:\n    type: projector/identity\n",
      "type: projector/split\n  index: [0, 0, 1]\n  discretizer:\n    type: discretizer/uniform\n    min: [0]\n"
      "    max: [1]\n    steps: [3]\n  projector:\n    type: projector/rbf\n    input_min: [0, 0]\n"
      "    input_max: [1, 1]\n    steps: [4, 4]\n",
      "type: projector/tile_coding\n  resolution: [0.1, 0.1, 0.1]\n",
  };
  for (const std::string& p : projectors) {
    auto tree = testing::build("projector:\n  " + p);
    auto* projector = tree->get<Projector>("projector");
    Projection out;
    const Vector in = vec({0.3, 0.6, 0.2});
    EXPECT_EQ(allocations_of([&] { projector->project(in, &out); }), 0u) << p;
    std::vector<Projection> outs;
    const std::vector<Vector> variants = {vec({0.1}), vec({0.5}), vec({0.9})};
    const Vector state = vec({0.3, 0.6});
    EXPECT_EQ(allocations_of([&] { projector->project(state, variants, &outs); }), 0u) << "variants: " << p;
  }
}

TEST(Allocation, SampleProjectorsAndLlrDoNotAllocatePerReadOrUpdate) {
  for (const std::string type : {"ann", "ertree"}) {
    auto tree = testing::build(
        "projector:\n  type: projector/sample/" + type + "\n  inputs: 3\n"
        "representation:\n  type: representation/llr\n  projector: projector\n  order: 1\n");
    auto* projector = tree->get<SampleProjector>("projector");
    auto* r = tree->get<Representation>("representation");
    Rng rng(1);
    Projection p;
    for (int i = 0; i < 300; ++i) {
      const Vector x = vec({rng.uniform(), rng.uniform(), rng.uniform()});
      projector->project(x, &p);
      r->write(p, vec({x.sum()}), 1.0);
    }
    r->finalize();
    const Vector q = vec({0.5, 0.5, 0.5});
    Vector out;
    EXPECT_EQ(allocations_of([&] { projector->project(q, &p); }), 0u) << type;
    projector->project(q, &p);
    EXPECT_EQ(allocations_of([&] { r->read(p, &out); }), 0u) << type;
    EXPECT_EQ(allocations_of([&] { r->update(p, 0.01); }), 0u) << type;
  }
}

TEST(Allocation, RepresentationsDoNotAllocatePerReadOrUpdate) {
  auto tree = testing::build(
      "ann:\n  type: representation/parameterized/ann\n  inputs: 3\n  hiddens: [10, 5]\n  eta: 0\n"
      "table:\n  type: representation/dictionary\n"
      "sum:\n  type: representation/additive\n  representation1: table\n  representation2: ann\n"
      "iterative:\n  type: representation/iterative\n  representation: ann\n");
  Projection p;
  p.set_dense(3);
  p.dense = vec({0.1, 0.2, 0.3});
  Vector out;
  const Vector target = vec({1});
  for (const char* name : {"ann", "table", "sum", "iterative"}) {
    auto* r = tree->get<Representation>(name);
    EXPECT_EQ(allocations_of([&] { r->read(p, &out); }), 0u) << name;
    EXPECT_EQ(allocations_of([&] { r->update(p, 0.1); }), 0u) << name;
  }
  auto* ann = tree->get<Representation>("ann");
  EXPECT_EQ(allocations_of([&] {
              ann->write(p, target, 1.0);
              ann->finalize();
            }),
            0u);
}

}  // namespace
}  // namespace grl
