// Projection and read/update cost of the projectors and representations, and the ANN forward and
// backward pass. Each benchmark reports the time per call; "per_feature" is the time per active
// feature (or per network weight for the ANN). Numbers: docs/performance/approximators.md.
#include <benchmark/benchmark.h>

#include <memory>

#include "grl/core/tree.h"
#include "grl/projectors/sample.h"
#include "grl/representations/representation.h"

namespace grl {
namespace {

std::unique_ptr<ConfigTree> build(const std::string& yaml) {
  auto tree = std::make_unique<ConfigTree>(ConfigTree::Options{false, 0, true, {}});
  tree->load_string(yaml, "bench.yaml");
  tree->instantiate();
  return tree;
}

// Inputs cycling through a fixed set of pseudo-random points in [0, 1]^d.
std::vector<Vector> inputs(Eigen::Index d, int n = 64) {
  Rng rng(1);
  std::vector<Vector> v;
  for (int i = 0; i < n; ++i) {
    Vector x(d);
    for (Eigen::Index k = 0; k < d; ++k) x[k] = rng.uniform();
    v.push_back(x);
  }
  return v;
}

size_t features(const Projection& p) {
  return p.kind == Projection::Kind::kDense ? static_cast<size_t>(p.dense.size()) : p.indices.size();
}

void per_feature(benchmark::State& state, double n) {
  state.counters["per_feature"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

const char* kProjectors[] = {
    // 0: Fourier, 3 inputs, order 3 (64 features)
    "type: projector/fourier\n  input_min: [0, 0, 0]\n  input_max: [1, 1, 1]\n  order: 3\n",
    // 1: Fourier, 3 inputs, order 7 (512 features)
    "type: projector/fourier\n  input_min: [0, 0, 0]\n  input_max: [1, 1, 1]\n  order: 7\n",
    // 2: triangular RBF, 3 inputs, 11^3 grid (8 active)
    "type: projector/rbf\n  input_min: [0, 0, 0]\n  input_max: [1, 1, 1]\n  steps: [11, 11, 11]\n",
    // 3: Gaussian RBF, 3 inputs, 11^3 grid, sigma 1 (about 30 active)
    "type: projector/rbf/gauss\n  input_min: [0, 0, 0]\n  input_max: [1, 1, 1]\n  steps: [11, 11, 11]\n",
    // 4: tile coding, 3 inputs, 16 tilings
    "type: projector/tile_coding\n  resolution: [0.1, 0.1, 0.1]\n",
    // 5: monomials of degree 3 in 3 inputs (20 features)
    "type: projector/monomial\n  operating_input: [0.5, 0.5, 0.5]\n  degree: 3\n",
    // 6: normalizing preprojector over Fourier order 3
    "type: projector/pre/normalizing\n  input_min: [0, 0, 0]\n  input_max: [1, 1, 1]\n  projector:\n"
    "    type: projector/fourier\n    input_min: [0, 0, 0]\n    input_max: [1, 1, 1]\n    order: 3\n",
    // 7: grid index, 3 inputs, 11^3 grid
    "type: projector/grid/index\n  discretizer:\n    type: discretizer/uniform\n    min: [0, 0, 0]\n"
    "    max: [1, 1, 1]\n    steps: [11, 11, 11]\n",
    // 8: identity (the input as a dense projection)
    "type: projector/identity\n",
    // 9: grid position, 3 inputs, 11^3 grid (the nearest grid point as a dense projection)
    "type: projector/grid/position\n  discretizer:\n    type: discretizer/uniform\n    min: [0, 0, 0]\n"
    "    max: [1, 1, 1]\n    steps: [11, 11, 11]\n",
    // 10: union of a triangular RBF grid and tile coding (8 + 16 features)
    "type: projector/multi\n  projector1:\n    type: projector/rbf\n    input_min: [0, 0, 0]\n"
    "    input_max: [1, 1, 1]\n    steps: [11, 11, 11]\n  projector2:\n    type: projector/tile_coding\n"
    "    resolution: [0.1, 0.1, 0.1]\n",
    // 11: split on the first input (2 sets), triangular RBF grid over the other two inputs
    "type: projector/split\n  index: [1, 0, 0]\n  discretizer:\n    type: discretizer/uniform\n"
    "    min: [0]\n    max: [1]\n    steps: [2]\n  projector:\n    type: projector/rbf\n"
    "    input_min: [0, 0]\n    input_max: [1, 1]\n    steps: [11, 11]\n",
    // 12: peaked preprojector over the triangular RBF grid
    "type: projector/pre/peaked\n  peaking: [2, 2, 2]\n  input_min: [0, 0, 0]\n  input_max: [1, 1, 1]\n"
    "  projector:\n    type: projector/rbf\n    input_min: [0, 0, 0]\n    input_max: [1, 1, 1]\n"
    "    steps: [11, 11, 11]\n",
    // 13: scaling preprojector over the triangular RBF grid
    "type: projector/pre/scaling\n  scaling: [0.5, 0.5, 0.5]\n  projector:\n    type: projector/rbf\n"
    "    input_min: [0, 0, 0]\n    input_max: [1, 1, 1]\n    steps: [11, 11, 11]\n",
};
const char* kProjectorNames[] = {"fourier3",    "fourier7",     "rbf",          "rbf_gauss",
                                 "tile_coding", "monomial3",    "pre_normalizing_fourier3",
                                 "grid_index",  "identity",     "grid_position", "multi_rbf_tc",
                                 "split_rbf",   "pre_peaked_rbf", "pre_scaling_rbf"};

void BM_Project(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  state.SetLabel(kProjectorNames[which]);
  auto tree = build(std::string("projector:\n  ") + kProjectors[which]);
  auto* projector = tree->get<Projector>("projector");
  const std::vector<Vector> xs = inputs(3);
  Projection p;
  size_t i = 0, total = 0;
  for (auto _ : state) {
    projector->project(xs[i++ & 63], &p);
    total += features(p);
    benchmark::DoNotOptimize(p.indices.data());
    benchmark::DoNotOptimize(p.dense.data());
  }
  per_feature(state, static_cast<double>(total) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_Project)->DenseRange(0, 13);

// Q-policy style: a 2-D state with 3 discrete actions. Specialised multi-variant projection
// against the default (concatenate, then project each) of the Projector base class.
void BM_ProjectVariants(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const bool baseline = state.range(1) != 0;
  state.SetLabel(std::string(kProjectorNames[which]) + (baseline ? " (default: concatenate)" : " (specialised)"));
  auto tree = build(std::string("projector:\n  ") + kProjectors[which]);
  auto* projector = tree->get<Projector>("projector");
  const std::vector<Vector> xs = inputs(2);
  std::vector<Vector> actions(3, Vector::Zero(1));
  actions[0][0] = 0.1;
  actions[1][0] = 0.5;
  actions[2][0] = 0.9;
  std::vector<Projection> out;
  size_t i = 0;
  for (auto _ : state) {
    if (baseline) projector->Projector::project(xs[i++ & 63], actions, &out);
    else projector->project(xs[i++ & 63], actions, &out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_ProjectVariants)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})->Args({6, 0})->Args({6, 1});

// Linear representation value + update through each projector (a TD step's representation work).
void BM_LinearReadUpdate(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  state.SetLabel(kProjectorNames[which]);
  auto tree = build(std::string("projector:\n  ") + kProjectors[which] +
                    "representation:\n  type: representation/parameterized/linear\n  memory: projector/memory\n");
  auto* projector = tree->get<Projector>("projector");
  auto* r = tree->get<Representation>("representation");
  const std::vector<Vector> xs = inputs(3);
  std::vector<Projection> ps(64);
  size_t total = 0;
  for (size_t k = 0; k < 64; ++k) {
    projector->project(xs[k], &ps[k]);
    total += features(ps[k]);
  }
  size_t i = 0;
  double sink = 0;
  for (auto _ : state) {
    const Projection& p = ps[i++ & 63];
    sink += r->value(p);
    r->update(p, 0.001);
  }
  benchmark::DoNotOptimize(sink);
  per_feature(state, static_cast<double>(total) / 64.0);
}
BENCHMARK(BM_LinearReadUpdate)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Arg(10)->Arg(11);

// Value + update of the composite representations on tile coding (16 binary features):
// 0 = representation/dictionary (keyed by the projection; all 64 keys present after warm-up),
// 1 = representation/additive of two linear representations (both learning),
// 2 = a single linear representation for comparison.
void BM_CompositeReadUpdate(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const char* linear = "    type: representation/parameterized/linear\n    memory: projector/memory\n";
  std::string yaml = std::string("projector:\n  ") + kProjectors[4];
  if (which == 0) {
    state.SetLabel("dictionary");
    yaml += "representation:\n  type: representation/dictionary\n";
  } else if (which == 1) {
    state.SetLabel("additive(linear, linear)");
    yaml += std::string("representation:\n  type: representation/additive\n  representation1:\n") + linear +
            "  representation2:\n" + linear;
  } else {
    state.SetLabel("linear");
    yaml += std::string("representation:\n") + linear;
  }
  auto tree = build(yaml);
  auto* projector = tree->get<Projector>("projector");
  auto* r = tree->get<Representation>("representation");
  const std::vector<Vector> xs = inputs(3);
  std::vector<Projection> ps(64);
  for (size_t k = 0; k < 64; ++k) {
    projector->project(xs[k], &ps[k]);
    r->update(ps[k], 0.001);
  }
  size_t i = 0;
  double sink = 0;
  for (auto _ : state) {
    const Projection& p = ps[i++ & 63];
    sink += r->value(p);
    r->update(p, 0.001);
  }
  benchmark::DoNotOptimize(sink);
  per_feature(state, 16);
}
BENCHMARK(BM_CompositeReadUpdate)->DenseRange(0, 2);

// Sample projectors with 2000 stored samples of a 3-D input; LLR read (order 0 and 1) on top.
void BM_SampleProjectRead(benchmark::State& state) {
  const bool forest = state.range(0) != 0;
  const int order = static_cast<int>(state.range(1));
  const bool read = state.range(2) != 0;
  const std::string projector =
      forest ? "type: projector/sample/ertree\n  samples: 2000\n  trees: 20\n  splits: 3\n  leaf_size: 5\n  inputs: 3\n"
             : "type: projector/sample/ann\n  samples: 2000\n  neighbors: 20\n  inputs: 3\n";
  state.SetLabel(std::string(forest ? "ertree" : "ann") + (read ? " + llr order " + std::to_string(order) : " project"));
  auto tree = build("projector:\n  " + projector +
                    "representation:\n  type: representation/llr\n  projector: projector\n  order: " +
                    std::to_string(order) + "\n");
  auto* p = tree->get<SampleProjector>("projector");
  auto* r = tree->get<Representation>("representation");
  Rng rng(2);
  Projection proj;
  for (int k = 0; k < 2000; ++k) {
    Vector x(3);
    for (Eigen::Index d = 0; d < 3; ++d) x[d] = rng.uniform();
    p->project(x, &proj);
    Vector y(1);
    y[0] = x.sum();
    r->write(proj, y, 1.0);
  }
  r->finalize();
  const std::vector<Vector> xs = inputs(3);
  size_t i = 0, total = 0;
  Vector out;
  for (auto _ : state) {
    p->project(xs[i++ & 63], &proj);
    total += proj.indices.size();
    if (read) r->read(proj, &out);
    benchmark::DoNotOptimize(proj.indices.data());
    benchmark::DoNotOptimize(out.data());
  }
  per_feature(state, static_cast<double>(total) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_SampleProjectRead)
    ->Args({0, 0, 0})->Args({0, 0, 1})->Args({0, 1, 1})->Args({1, 0, 0})->Args({1, 0, 1})->Args({1, 1, 1});

// ANN forward (read) and forward + backward (write) for a 3-H-H-1 network; per_feature = per
// weight. The batch update (finalize) is measured separately per batch of one.
void BM_Ann(benchmark::State& state) {
  const int hidden = static_cast<int>(state.range(0));
  const int mode = static_cast<int>(state.range(1));  // 0 read, 1 write, 2 write + finalize (RPROP)
  state.SetLabel(std::string(mode == 0 ? "forward" : mode == 1 ? "forward+backward" : "forward+backward+rprop step") +
                 ", 3-" + std::to_string(hidden) + "-" + std::to_string(hidden) + "-1");
  auto tree = build("representation:\n  type: representation/parameterized/ann\n  inputs: 3\n  hiddens: [" +
                    std::to_string(hidden) + ", " + std::to_string(hidden) + "]\n  eta: 0\n");
  auto* r = tree->get<ParameterizedRepresentation>("representation");
  const std::vector<Vector> xs = inputs(3);
  std::vector<Projection> ps(64);
  for (size_t k = 0; k < 64; ++k) {
    ps[k].set_dense(3);
    ps[k].dense = xs[k];
  }
  Vector target(1);
  target[0] = 0.5;
  Vector out;
  size_t i = 0;
  for (auto _ : state) {
    const Projection& p = ps[i++ & 63];
    if (mode == 0) {
      r->read(p, &out);
      benchmark::DoNotOptimize(out.data());
    } else {
      r->write(p, target, 1.0);
      if (mode == 2) r->finalize();
    }
  }
  if (mode == 1) r->finalize();
  per_feature(state, static_cast<double>(r->size()));
}
BENCHMARK(BM_Ann)->Args({10, 0})->Args({10, 1})->Args({10, 2})->Args({50, 0})->Args({50, 1})->Args({50, 2});

}  // namespace
}  // namespace grl
