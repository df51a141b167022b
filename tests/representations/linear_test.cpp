// representation/parameterized/linear (algorithm facts B.2): reads, updates, initialisation,
// storage modes, reset, clamping, save/load and memory use.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <numeric>

#include "grl/core/rng.h"
#include "grl/representations/representation.h"
#include "grl/traces/trace.h"
#include "support/test_util.h"

namespace grl {
namespace {

constexpr int64_t kSparseMemory = 8388608;  // 2^23: stored sparsely
constexpr int64_t kDenseMemory = 1000;      // stored densely

std::unique_ptr<ConfigTree> linear(const std::string& params, uint64_t seed = 0) {
  return testing::build("r:\n  type: representation/parameterized/linear\n" + params, seed);
}

std::unique_ptr<ConfigTree> linear_memory(int64_t memory, const std::string& more = "",
                                          uint64_t seed = 0) {
  return linear("  memory: " + std::to_string(memory) + "\n" + more, seed);
}

ParameterizedRepresentation& rep(const ConfigTree& tree) {
  auto* r = tree.get<ParameterizedRepresentation>("r");
  EXPECT_NE(r, nullptr);
  return *r;
}

Projection binary(std::initializer_list<int64_t> indices) {
  Projection p;
  p.set_index(indices.size());
  std::copy(indices.begin(), indices.end(), p.indices.begin());
  return p;
}

Projection weighted(std::initializer_list<int64_t> indices, std::initializer_list<double> weights) {
  Projection p;
  p.set_weighted(indices.size());
  std::copy(indices.begin(), indices.end(), p.indices.begin());
  std::copy(weights.begin(), weights.end(), p.weights.begin());
  return p;
}

Projection dense(std::initializer_list<double> values) {
  Projection p;
  p.set_dense(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) p.dense[i++] = v;
  return p;
}

double value_at(const Representation& r, int64_t index) { return r.value(binary({index})); }

// Parameters 0, 1, 2, ... so that reads are easy to compute.
void set_ramp(ParameterizedRepresentation& r) {
  Vector params(static_cast<Eigen::Index>(r.size()));
  std::iota(params.data(), params.data() + params.size(), 0.0);
  r.set_params(params);
}

TEST(LinearRepresentation, BinaryReadIsTheMeanOfTheIndexedParameters) {
  auto tree = linear_memory(100);
  auto& r = rep(*tree);
  set_ramp(r);
  EXPECT_DOUBLE_EQ(r.value(binary({3, 10, 20, 7})), (3 + 10 + 20 + 7) / 4.0);
  EXPECT_DOUBLE_EQ(r.value(binary({99})), 99.0);
  Vector out;
  r.read(binary({1, 2, 3}), &out);
  ASSERT_EQ(out.size(), 1);
  EXPECT_DOUBLE_EQ(out[0], 2.0);
}

TEST(LinearRepresentation, BinaryUpdateMovesThePredictionByExactlyDelta) {
  for (int64_t memory : {kDenseMemory, kSparseMemory}) {
    auto tree = linear_memory(memory);
    auto& r = rep(*tree);
    const Projection p = binary({5, 17, 230, 999, 42, 8, 600, 12});
    const double before = r.value(p);
    const double single = value_at(r, 17);
    r.update(p, 0.37);
    EXPECT_NEAR(r.value(p) - before, 0.37, 1e-12) << "memory " << memory;
    // Every indexed parameter moved by delta (not delta / n).
    EXPECT_NEAR(value_at(r, 17) - single, 0.37, 1e-12);
    // write() moves alpha of the way to the target.
    const double v = r.value(p);
    r.write(p, Vector::Constant(1, 10.0), 0.25);
    EXPECT_NEAR(r.value(p), v + 0.25 * (10.0 - v), 1e-12);
    // Invalid indices (removed by a replacing trace) are skipped.
    const double untouched = value_at(r, 3);
    Projection q = binary({3, Projection::kInvalid});
    q.indices[0] = Projection::kInvalid;
    r.update(q, 1.0);
    EXPECT_DOUBLE_EQ(value_at(r, 3), untouched);
  }
}

TEST(LinearRepresentation, WeightedAndDenseReadsAreDotProductsAndUpdatesAreNormalised) {
  auto tree = linear_memory(10);
  auto& r = rep(*tree);
  set_ramp(r);
  // Weighted index projection: sum w_k phi_k.
  const Projection w = weighted({2, 5, 9}, {0.5, 0.25, 1.0});
  EXPECT_DOUBLE_EQ(r.value(w), 2 * 0.5 + 5 * 0.25 + 9 * 1.0);
  r.update(w, 2.0);
  EXPECT_NEAR(r.value(w), 11.25 + 2.0, 1e-12);
  // Each parameter moved by phi_k delta / sum phi^2.
  const double norm = 0.25 + 0.0625 + 1.0;
  EXPECT_NEAR(value_at(r, 5), 5 + 0.25 * 2.0 / norm, 1e-12);
  // Dense projection over the whole memory.
  set_ramp(r);
  const Projection d = dense({1, 0, 2, 0.5, 0, 0, 0, 0, 0, -1});
  EXPECT_DOUBLE_EQ(r.value(d), 0 + 2 * 2 + 3 * 0.5 - 9);
  r.update(d, -1.5);
  EXPECT_NEAR(r.value(d), -3.5 - 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(value_at(r, 1), 1.0);  // zero features are not touched
  // A tiny norm is floored at 0.001: the prediction moves by delta * norm / 0.001.
  set_ramp(r);
  const Projection tiny = weighted({4, 6}, {0.01, 0.01});
  const double v = r.value(tiny);
  r.update(tiny, 1.0);
  EXPECT_NEAR(r.value(tiny) - v, 0.0002 / 0.001, 1e-12);
}

TEST(LinearRepresentation, InitialValuesAreUniformInTheInitRange) {
  auto tree = linear_memory(kDenseMemory, "  init_min: [2]\n  init_max: [5]\n");
  auto& r = rep(*tree);
  const Vector p = r.params();
  ASSERT_EQ(p.size(), kDenseMemory);
  EXPECT_GE(p.minCoeff(), 2.0);
  EXPECT_LT(p.maxCoeff(), 5.0);
  EXPECT_LT(p.minCoeff(), 2.05);
  EXPECT_GT(p.maxCoeff(), 4.95);
  EXPECT_NEAR(p.mean(), 3.5, 5 * 3 / std::sqrt(12.0 * kDenseMemory));
  const double var = (p.array() - p.mean()).square().mean();
  EXPECT_NEAR(var, 9.0 / 12, 0.15);
  // Quarters of the range are about equally full.
  for (int q = 0; q < 4; ++q) {
    const long n = (p.array() >= 2 + 0.75 * q && p.array() < 2.75 + 0.75 * q).count();
    EXPECT_NEAR(n, 250, 5 * std::sqrt(1000 * 0.25 * 0.75)) << "quarter " << q;
  }
  // Per-output ranges.
  auto two = linear_memory(50, "  outputs: 2\n  init_min: [0, 10]\n  init_max: [1, 11]\n");
  Vector out;
  for (int64_t k = 0; k < 50; ++k) {
    rep(*two).read(binary({k}), &out);
    ASSERT_EQ(out.size(), 2);
    EXPECT_TRUE(out[0] >= 0 && out[0] < 1) << out[0];
    EXPECT_TRUE(out[1] >= 10 && out[1] < 11) << out[1];
  }
}

TEST(LinearRepresentation, InitialValuesAreReproducibleAndIndependentOfTouchOrder) {
  auto a = linear_memory(kSparseMemory, "", 7), b = linear_memory(kSparseMemory, "", 7),
       c = linear_memory(kSparseMemory, "", 8);
  // a reads indices upwards; b first updates other entries, then reads downwards.
  std::vector<double> va, vb;
  for (int64_t k = 0; k < 200; ++k) va.push_back(value_at(rep(*a), k * 41943));
  for (int64_t k = 0; k < 50; ++k) rep(*b).update(binary({kSparseMemory - 1 - k}), 0.5);
  for (int64_t k = 199; k >= 0; --k) vb.push_back(value_at(rep(*b), k * 41943));
  std::reverse(vb.begin(), vb.end());
  EXPECT_EQ(va, vb);
  // Another seed gives other values.
  int same = 0;
  for (int64_t k = 0; k < 200; ++k)
    same += value_at(rep(*c), k * 41943) == va[static_cast<size_t>(k)];
  EXPECT_EQ(same, 0);
  // The values are spread over [0, 1).
  const double mean = std::accumulate(va.begin(), va.end(), 0.0) / va.size();
  EXPECT_NEAR(mean, 0.5, 5 / std::sqrt(12.0 * 200));
}

TEST(LinearRepresentation, DenseAndSparseStorageGiveIdenticalValues) {
  auto d = linear_memory(kDenseMemory, "  init_min: [-1]\n  init_max: [3]\n", 3);
  auto s = linear_memory(kSparseMemory, "  init_min: [-1]\n  init_max: [3]\n", 3);
  for (int64_t k = 0; k < kDenseMemory; ++k)
    ASSERT_EQ(value_at(rep(*d), k), value_at(rep(*s), k)) << "index " << k;
  // The same updates keep them identical.
  Rng rng(11);
  for (int i = 0; i < 500; ++i) {
    Projection p = binary({0, 0, 0, 0});
    for (int64_t& idx : p.indices) idx = static_cast<int64_t>(rng.integer(kDenseMemory));
    const double delta = rng.uniform(-1, 1);
    rep(*d).update(p, delta);
    rep(*s).update(p, delta);
    ASSERT_EQ(rep(*d).value(p), rep(*s).value(p));
  }
  for (int64_t k = 0; k < kDenseMemory; ++k) ASSERT_EQ(value_at(rep(*d), k), value_at(rep(*s), k));
}

TEST(LinearRepresentation, ResetRedrawsAndForgetsUpdates) {
  for (int64_t memory : {kDenseMemory, kSparseMemory}) {
    auto tree = linear_memory(memory);
    auto& r = rep(*tree);
    std::vector<double> initial;
    for (int64_t k = 0; k < 100; ++k) initial.push_back(value_at(r, k));
    r.update(binary({1, 2, 3}), 5.0);
    r.reset(1);  // run 1: a new random stream
    int same = 0;
    for (int64_t k = 0; k < 100; ++k) same += value_at(r, k) == initial[static_cast<size_t>(k)];
    EXPECT_EQ(same, 0) << "memory " << memory;
    r.reset(0);  // run 0 again: the original values, without the update
    for (int64_t k = 0; k < 100; ++k) ASSERT_EQ(value_at(r, k), initial[static_cast<size_t>(k)]);
  }
}

TEST(LinearRepresentation, OutputsAreClampedToTheOutputRange) {
  auto tree = linear_memory(10, "  output_min: [-1]\n  output_max: [1]\n");
  auto& r = rep(*tree);
  set_ramp(r);
  EXPECT_DOUBLE_EQ(r.value(binary({5, 7})), 1.0);
  Vector out;
  r.read(binary({5, 7}), &out);
  EXPECT_DOUBLE_EQ(out[0], 1.0);
  EXPECT_DOUBLE_EQ(r.value(binary({0, 1})), 0.5);
  r.update(binary({0}), -10);
  EXPECT_DOUBLE_EQ(r.value(binary({0})), -1.0);
  // Without `limit` the parameter itself is not clamped.
  EXPECT_DOUBLE_EQ(r.params()[0], -10.0);
  // With `limit` it is.
  auto limited = linear_memory(10, "  output_min: [-1]\n  output_max: [1]\n  limit: 1\n");
  rep(*limited).update(binary({0, 1}), 100);
  EXPECT_DOUBLE_EQ(rep(*limited).params()[0], 1.0);
  EXPECT_DOUBLE_EQ(rep(*limited).params()[1], 1.0);
}

TEST(LinearRepresentation, SaveAndLoadRoundTrip) {
  const std::string dir = testing::temp_dir("linear-save");
  for (int64_t memory : {kDenseMemory, kSparseMemory}) {
    auto tree = linear_memory(memory, "  init_min: [-2]\n  init_max: [2]\n");
    auto& r = rep(*tree);
    r.update(binary({1, 500, 999}), 3.0);
    r.update(binary({1, 2}), -1.0);
    std::vector<double> saved;
    for (int64_t k = 0; k < kDenseMemory; ++k) saved.push_back(value_at(r, k));
    const std::string prefix = dir + "/m" + std::to_string(memory) + "-";
    r.walk(Configuration{{"action", std::string("save")}, {"file", prefix}});
    const std::string file = prefix + "_r.dat";
    EXPECT_FALSE(testing::read_file(file).empty()) << file;
    // Change it (and even re-draw everything), then load.
    r.update(binary({1, 7}), 9.0);
    r.reset(3);
    r.walk(Configuration{{"action", std::string("load")}, {"file", prefix}});
    for (int64_t k = 0; k < kDenseMemory; ++k)
      ASSERT_EQ(value_at(r, k), saved[static_cast<size_t>(k)])
          << "index " << k << " memory " << memory;
    // A fresh object of the same configuration loads it too.
    auto other = linear_memory(memory, "  init_min: [-2]\n  init_max: [2]\n", 99);
    rep(*other).walk(Configuration{{"action", std::string("load")}, {"file", prefix}});
    for (int64_t k = 0; k < kDenseMemory; ++k)
      ASSERT_EQ(value_at(rep(*other), k), saved[static_cast<size_t>(k)]);
  }
  // A file of another configuration is refused with a clear message.
  auto wrong = linear_memory(2000, "  init_min: [-2]\n  init_max: [2]\n");
  try {
    rep(*wrong).walk(Configuration{{"action", std::string("load")}, {"file", dir + "/m1000-"}});
    FAIL() << "loading a file of another configuration should fail";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("another configuration"), std::string::npos) << e.what();
  }
  // A truncated file too.
  const std::string good = testing::read_file(dir + "/m1000-_r.dat");
  {
    std::ofstream out(dir + "/cut-_r.dat", std::ios::binary);
    out << good.substr(0, good.size() - 5);
  }
  auto fresh = linear_memory(kDenseMemory, "  init_min: [-2]\n  init_max: [2]\n");
  EXPECT_THROW(
      rep(*fresh).walk(Configuration{{"action", std::string("load")}, {"file", dir + "/cut-"}}),
      ConfigError);
}

// version() (Representation::version) changes with every call that may change a prediction, in
// both storage modes, and stays while the representation is only read: a policy's read of a
// value is reused (Transition::ValueRead) only while it holds.
TEST(LinearRepresentation, VersionChangesWithEveryChangeAndOnlyThen) {
  const std::string dir = testing::temp_dir("linear-version");
  for (int64_t memory : {kDenseMemory, kSparseMemory}) {
    auto tree = linear_memory(memory);
    auto& r = rep(*tree);
    auto changes = [&](const char* what, const std::function<void()>& call) {
      const uint64_t before = r.version();
      call();
      EXPECT_NE(r.version(), before) << what << ", memory " << memory;
    };
    ASSERT_NE(r.version(), 0u) << "the linear representation keeps a version";
    const uint64_t start = r.version();
    Vector out;
    r.value(binary({1, 2}));
    r.read(binary({1, 2}), &out);
    EXPECT_EQ(r.version(), start) << "reads, memory " << memory;
    changes("update(p, delta)", [&] { r.update(binary({1, 2}), 0.5); });
    changes("update(p, Vector)", [&] { r.update(binary({3}), Vector::Constant(1, 0.5)); });
    changes("update_toward", [&] { r.update_toward(binary({4, 5}), 1.0, 0.1); });
    changes("write", [&] { r.write(binary({6}), Vector::Constant(1, 2.0), 1.0); });
    auto trace_tree = testing::build("t: {type: trace/enumerated/replacing}\n");
    Trace& trace = *trace_tree->get<Trace>("t");
    trace.add(binary({7, 8}), 0.6305);
    changes("update(trace, delta)", [&] { r.update(trace, 0.25); });
    if (memory == kDenseMemory) {  // (a sparse memory's parameter vector would be 64 MB)
      const uint64_t before = r.version();
      const Vector params = r.params();
      EXPECT_EQ(r.version(), before) << "params()";
      changes("set_params", [&] { r.set_params(params); });
    }
    changes("reset", [&] { r.reset(1); });
    const std::string prefix = dir + "/m" + std::to_string(memory) + "-";
    r.walk(Configuration{{"action", std::string("save")}, {"file", prefix}});
    changes("load", [&] { r.walk(Configuration{{"action", std::string("load")}, {"file", prefix}}); });
  }
}

TEST(LinearRepresentation, IndexOutsideTheMemoryAndNonFiniteUpdatesAreErrors) {
  auto tree = linear_memory(100);
  auto& r = rep(*tree);
  try {
    r.value(binary({5, 100}));
    FAIL() << "index 100 of memory 100 should be refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the memory"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("r"), std::string::npos);
  }
  EXPECT_THROW(r.update(binary({5, 100}), 1.0), ConfigError);
  EXPECT_THROW(r.update(binary({5}), kNaN), NumericError);
  EXPECT_THROW(r.update(binary({5}), kInf), NumericError);
}

// The sparse table checks the range in its lookup pass: an index at the memory size, or a
// negative one other than the removed-index mark, is refused; the mark is skipped.
TEST(LinearRepresentation, SparseTableRefusesIndicesOutsideTheMemory) {
  const int64_t memory = int64_t(1) << 23;
  auto tree = linear_memory(memory);
  auto& r = rep(*tree);
  const double before = r.value(binary({5}));
  for (int64_t bad : {memory, memory + 7, int64_t(-5)}) {
    try {
      r.value(binary({5, bad, 6}));
      FAIL() << "index " << bad << " of memory " << memory << " should be refused";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("feature index " + std::to_string(bad) + " is outside"),
                std::string::npos) << e.what();
    }
    EXPECT_THROW(r.update(binary({5, bad}), 1.0), ConfigError);
  }
  // A refused update changed nothing, the removed-index mark is skipped, the last index is valid.
  EXPECT_EQ(r.value(binary({5})), before);
  EXPECT_DOUBLE_EQ(r.value(binary({5, Projection::kInvalid})), before / 2);
  EXPECT_NO_THROW(r.value(binary({memory - 1})));
}

long rss_kb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

TEST(LinearRepresentation, AHugeMemoryDoesNotAllocateItsParameters) {
  const long before = rss_kb();
  ASSERT_GT(before, 0);
  auto tree = linear_memory(int64_t(1) << 26);  // 2^26 doubles would be 512 MB
  auto& r = rep(*tree);
  EXPECT_EQ(r.size(), size_t(1) << 26);
  // Use it like a learner: a few thousand features read and updated.
  Rng rng(5);
  double sum = 0;
  for (int i = 0; i < 5000; ++i) {
    Projection p = binary({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    for (int64_t& idx : p.indices) idx = static_cast<int64_t>(rng.integer(int64_t(1) << 26));
    sum += r.value(p);
    r.update(p, 0.01);
  }
  const long growth_mb = (rss_kb() - before) / 1024;
  EXPECT_LT(growth_mb, 50) << "resident memory grew by " << growth_mb << " MB";
  // The initial values are still U(0, 1) (a read of 16 features has standard deviation 0.072).
  EXPECT_NEAR(sum / 5000, 0.5, 5 * 0.072 / std::sqrt(5000.0));
}

// The features of step `step` of the comparisons below: their range widens over time, so the
// sparse table keeps growing.
int64_t feature_range(int step, int64_t memory) { return std::min<int64_t>(memory, 40 + step * 4); }

// 16 indices below `range`, with repeats, and one removed index every seventh step.
Projection random_projection(Rng* rng, int64_t range, int step) {
  Projection p;
  p.set_index(16);
  for (int64_t& k : p.indices) k = static_cast<int64_t>(rng->integer(static_cast<uint64_t>(range)));
  if (step % 7 == 3) p.indices[5] = Projection::kInvalid;
  return p;
}

// Two linear representations with the same initial weights, and a replacing trace.
struct Twins {
  explicit Twins(int64_t memory)
      : a(linear_memory(memory, "", 5)),
        b(linear_memory(memory, "", 5)),
        traces(testing::build("t: {type: trace/enumerated/replacing}\n")),
        ra(rep(*a)),
        rb(rep(*b)),
        trace(*traces->get<Trace>("t")) {}
  std::unique_ptr<ConfigTree> a, b, traces;
  Representation &ra, &rb;
  Trace& trace;
};

// Runs 3000 steps on twins with sparse and with dense memory: step(twins, p, step, rng) moves
// both by the same amount in two different ways (p: the step's random projection). All features
// must stay equal bit for bit: compared every 250 steps (both are reset at step 1500) and at the
// end.
template <class Step>
void expect_twins_agree(uint64_t seed, Step step) {
  for (int64_t memory : {kSparseMemory, kDenseMemory}) {
    Twins twins(memory);
    Rng rng(seed);
    for (int k = 0; k < 3000; ++k) {
      const int64_t range = feature_range(k, memory);
      step(twins, random_projection(&rng, range, k), k, rng);
      if (k == 1500) {
        twins.ra.reset(0);
        twins.rb.reset(0);
      }
      if (k % 250 == 0) {
        for (int64_t f = 0; f < range; f += 3)
          ASSERT_EQ(value_at(twins.ra, f), value_at(twins.rb, f)) << "feature " << f << " step " << k;
      }
    }
    if (memory == kDenseMemory) {
      EXPECT_TRUE(rep(*twins.a).params() == rep(*twins.b).params());
    }
    for (int64_t f = 0; f < std::min<int64_t>(memory, 12040); ++f)
      ASSERT_EQ(value_at(twins.ra, f), value_at(twins.rb, f)) << "feature " << f;
  }
}

// Updating through a trace equals updating each entry with delta * weight, bit for bit, also when
// the sparse table grows between updates (the representation keeps in each entry where its
// parameters are), when entries lose indices to newer ones, when the trace reuses its slots, and
// after a reset.
TEST(LinearRepresentation, TraceUpdatesEqualUpdatingEachEntry) {
  expect_twins_agree(11, [](Twins& t, const Projection& p, int step, Rng& rng) {
    const double delta = rng.uniform(-1, 1);
    t.ra.update(t.trace, delta);
    for (size_t i = 0; i < t.trace.size(); ++i)
      t.rb.update(t.trace.entry(i).projection, delta * t.trace.entry(i).weight);
    t.trace.add(p, step % 100 == 99 ? 0.0 : 0.6305);
  });
}

// update_toward (the TD step: delta = target - value, then update by alpha * delta) equals the
// two calls bit for bit: the returned delta and every parameter. Its remembered parameter
// positions serve the trace entry of the same projection at the next trace update; the
// comparison goes through a trace for that, with repeats and removed indices in the
// projections, a table that keeps growing, and a reset.
TEST(LinearRepresentation, UpdateTowardEqualsValueThenUpdate) {
  expect_twins_agree(12, [](Twins& t, const Projection& p, int step, Rng& rng) {
    const double target = rng.uniform(-2, 2), alpha = rng.uniform(0, 1);
    const double da = t.ra.update_toward(p, target, alpha);
    const double db = target - t.rb.value(p);
    t.rb.update(p, alpha * db);
    ASSERT_EQ(da, db) << "step " << step;
    const double decay = step % 100 == 99 ? 0.0 : 0.6305;
    t.ra.update(t.trace, alpha * da * decay);
    for (size_t i = 0; i < t.trace.size(); ++i)
      t.rb.update(t.trace.entry(i).projection, alpha * db * decay * t.trace.entry(i).weight);
    t.trace.add(p, decay);
  });
}

// values() reads a Q policy's actions in one pass: bit for bit what value() gives each, for
// every batch size, for present and absent parameters, with removed indices, in dense and sparse
// storage and with a memory that is not a power of two; a bad index is the same error.
TEST(LinearRepresentation, BatchReadEqualsReadingEachProjection) {
  for (int64_t memory : {kSparseMemory, int64_t(5000000), kDenseMemory}) {
    auto tree = linear_memory(memory, "", 4);
    Representation& r = rep(*tree);
    Rng rng(11);
    std::vector<Projection> ps(5);
    for (int round = 0; round < 200; ++round) {
      const size_t n = 1 + round % 5, m = round % 7 == 6 ? 3 : 16;
      for (size_t k = 0; k < n; ++k) {
        ps[k].set_index(m);
        for (size_t j = 0; j < m; ++j) ps[k].indices[j] = static_cast<int64_t>(rng.uniform(0, 1) * 300) * (memory / 300);
        if (round % 11 == 10) ps[k].indices[m / 2] = Projection::kInvalid;
      }
      if (round % 13 == 12) ps[n - 1].set_index(m + 1), ps[n - 1].indices[m] = 7;  // sizes differ
      double batch[5];
      r.values(ps.data(), n, batch);
      for (size_t k = 0; k < n; ++k)
        ASSERT_EQ(batch[k], r.value(ps[k])) << "memory " << memory << " round " << round << " k " << k;
      if (round % 3 == 0) r.update(ps[round % n], rng.uniform(-1, 1));  // parameters present and absent
    }
    ps[1].set_index(16);
    for (size_t j = 0; j < 16; ++j) ps[1].indices[j] = static_cast<int64_t>(j);
    ps[1].indices[9] = memory + 3;
    double out[3];
    try {
      r.values(ps.data(), 3, out);
      FAIL() << "index " << memory + 3 << " should be refused";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("feature index " + std::to_string(memory + 3) + " is outside"),
                std::string::npos) << e.what();
    }
  }
}

// A bad index or a non-finite step changes nothing, as for update().
TEST(LinearRepresentation, UpdateTowardChecksBeforeChanging) {
  auto tree = linear_memory(kSparseMemory);
  Representation& r = rep(*tree);
  const double before = value_at(r, 3);
  EXPECT_THROW(r.update_toward(binary({3, kSparseMemory}), 1.0, 0.5), ConfigError);
  EXPECT_EQ(value_at(r, 3), before);
  EXPECT_THROW(r.update_toward(binary({3, 4}), kInf, 0.5), NumericError);
  EXPECT_EQ(value_at(r, 3), before);
}

}  // namespace
}  // namespace grl
