#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "grl/projectors/projector.h"
#include "support/test_util.h"

namespace grl {
namespace {

std::unique_ptr<ConfigTree> tile_coder(const std::string& params) {
  return testing::build("p:\n  type: projector/tile_coding\n" + params);
}

std::vector<int64_t> indices(const Projector& p, std::initializer_list<double> x) {
  Vector v(static_cast<Eigen::Index>(x.size()));
  Eigen::Index i = 0;
  for (double d : x) v[i++] = d;
  Projection out;
  p.project(v, &out);
  EXPECT_TRUE(out.binary());
  return out.indices;
}

// Expected indices computed independently from the algorithm facts (B.1): quantise
// q = floor(x * T / r), tiling j offsets dimension i by j(1 + 2i), coordinates
// (q - ((q - b) mod T)) [mod W], hash (449 ^ (n+1), MurmurHash2 mixing), index = hash mod N.
TEST(TileCoding, IndicesMatchTheReferenceHash) {
  auto tree = tile_coder(
      "  tilings: 16\n  memory: 8388608\n  resolution: [0.31415, 3.1415, 3]\n  wrapping: [6.283, 0, 0]\n");
  const auto& p = *tree->get<Projector>("p");
  const std::vector<int64_t> expected = {5821847, 1932446, 7845428, 2027437, 6231286, 6280115,
                                         6722062, 2251944, 3141052, 4107942, 163660,  1705814,
                                         1905811, 1459830, 5196641, 5934789};
  EXPECT_EQ(indices(p, {1.0, -2.0, 3.0}), expected);
}

TEST(TileCoding, IndicesWithNonPowerOfTwoMemory) {
  auto tree = tile_coder("  tilings: 4\n  memory: 1000\n  resolution: [1, 1]\n");
  EXPECT_EQ(indices(*tree->get<Projector>("p"), {0.5, 0.25}), (std::vector<int64_t>{227, 966, 427, 552}));
}

TEST(TileCoding, WrappingMapsAPeriodApartToTheSameTiles) {
  auto tree = tile_coder("  tilings: 16\n  memory: 8388608\n  resolution: [0.31415, 3.1415, 3]\n  wrapping: [6.283, 0, 0]\n");
  const auto& p = *tree->get<Projector>("p");
  EXPECT_EQ(indices(p, {1.0, -2.0, 3.0}), indices(p, {1.0 + 6.283, -2.0, 3.0}));
  EXPECT_EQ(indices(p, {0.01, 1.0, 0.0}), indices(p, {0.01 - 6.283, 1.0, 0.0}));
}

TEST(TileCoding, NeighboursShareTilesInProportionToDistance) {
  auto tree = tile_coder("  tilings: 16\n  memory: 8388608\n  resolution: [1.6]\n");
  const auto& p = *tree->get<Projector>("p");
  // Tiles are 1.6 wide, tilings offset by 0.1: moving by k * 0.1 changes exactly k tiles.
  for (int k = 0; k <= 16; ++k) {
    const auto a = indices(p, {0.05}), b = indices(p, {0.05 + 0.1 * k});
    int shared = 0;
    for (size_t j = 0; j < a.size(); ++j) shared += a[j] == b[j];
    EXPECT_EQ(shared, 16 - k) << "distance " << 0.1 * k;
  }
}

TEST(TileCoding, IndicesAreInsideMemoryAndDistinctPerTiling) {
  auto tree = tile_coder("  tilings: 8\n  memory: 997\n  resolution: [0.5, 0.5]\n");
  const auto& p = *tree->get<Projector>("p");
  Rng rng(3);
  for (int k = 0; k < 1000; ++k) {
    const auto idx = indices(p, {rng.uniform(-10, 10), rng.uniform(-10, 10)});
    ASSERT_EQ(idx.size(), 8u);
    for (int64_t i : idx) ASSERT_TRUE(i >= 0 && i < 997);
  }
}

TEST(TileCoding, SafeModeGivesDistinctIndicesToDistinctTiles) {
  // A tiny memory forces collisions; with safe = 1 claimed slots are never shared.
  auto tree = tile_coder("  tilings: 4\n  memory: 64\n  safe: 1\n  resolution: [1]\n");
  const auto& p = *tree->get<Projector>("p");
  std::set<std::pair<int64_t, int>> seen;  // (index, tile identity)
  std::map<int64_t, std::pair<int, int>> owner;
  for (int x = 0; x < 12; ++x) {
    const auto idx = indices(p, {x + 0.5});
    for (int j = 0; j < 4; ++j) {
      // Tile identity in tiling j: which 1-wide tile (offset j/4) contains x + 0.5.
      const int tile = static_cast<int>(std::floor((x + 0.5) * 4 - j) / 4.0);
      auto [it, inserted] = owner.emplace(idx[static_cast<size_t>(j)], std::make_pair(j, tile));
      if (!inserted) {
        EXPECT_EQ(it->second, std::make_pair(j, tile)) << "slot " << idx[static_cast<size_t>(j)] << " shared";
      }
    }
  }
}

TEST(TileCoding, BadWrappingIsAConfigurationError) {
  const std::string e = testing::build_error(
      "p:\n  type: projector/tile_coding\n  resolution: [0.3]\n  wrapping: [1.0]\n");
  EXPECT_NE(e.find("p: wrapping 1 of dimension 0 is not a multiple"), std::string::npos) << e;
}

// --- An independent implementation of the facts' algorithm (B.1), written for clarity ---------

int64_t positive_mod(int64_t a, int64_t m) { return ((a % m) + m) % m; }

std::vector<int64_t> reference_indices(const std::vector<double>& x,
                                       const std::vector<double>& resolution,
                                       const std::vector<double>& wrapping, int tilings,
                                       int64_t memory) {
  const size_t n = x.size();
  std::vector<int64_t> q(n), w(n);
  for (size_t i = 0; i < n; ++i) {
    const double scale = tilings / resolution[i];
    q[i] = static_cast<int64_t>(std::floor(x[i] * scale));
    w[i] = static_cast<int64_t>(std::llround(wrapping[i] * scale));
  }
  std::vector<int64_t> out;
  for (int j = 0; j < tilings; ++j) {
    std::vector<int32_t> coords;
    for (size_t i = 0; i < n; ++i) {
      const int64_t b = static_cast<int64_t>(j) * static_cast<int64_t>(1 + 2 * i);
      int64_t c = q[i] - positive_mod(q[i] - b, tilings);
      if (w[i] != 0) c = positive_mod(c, w[i]);
      coords.push_back(static_cast<int32_t>(c));
    }
    coords.push_back(j);
    const uint32_t m = 0x5bd1e995;
    uint32_t h = 449u ^ static_cast<uint32_t>(coords.size());
    for (int32_t c : coords) {
      uint32_t k = static_cast<uint32_t>(c);
      k *= m;
      k ^= k >> 24;
      k *= m;
      h *= m;
      h ^= k;
    }
    h ^= h >> 13;
    h *= m;
    h ^= h >> 15;
    out.push_back(static_cast<int64_t>(h % static_cast<uint64_t>(memory)));
  }
  return out;
}

std::string yaml_vector(const std::vector<double>& v) {
  std::ostringstream os;
  os.precision(17);
  os << "[";
  for (size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
  os << "]";
  return os.str();
}

TEST(TileCoding, OptimisedKernelMatchesAnIndependentImplementation) {
  struct Config {
    int tilings;
    int64_t memory;
    std::vector<double> resolution, wrapping;
  };
  const std::vector<Config> configs = {
      {16, 8388608, {0.31415, 3.1415, 3}, {6.283, 0, 0}},  // the pendulum experiment
      {1, 1000, {0.5}, {0}},
      {7, 999983, {1, 2}, {0, 0}},
      {16, 4096, {1, 1, 1}, {0.5, 0, 3}},  // a wrap of 8 tiles, below the number of tilings
      {32, 12345, {0.1, 0.2, 0.3, 0.4, 0.5}, {0, 0.4, 0, 0, 0}},
      {3,
       67108864,
       {0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7},
       {0, 0, 0, 0, 0, 0, 0, 0, 0}},  // generic kernel
  };
  Rng rng(17);
  for (const Config& c : configs) {
    std::vector<double> wrap = c.wrapping;
    auto tree = tile_coder("  tilings: " + std::to_string(c.tilings) +
                           "\n  memory: " + std::to_string(c.memory) + "\n  resolution: " +
                           yaml_vector(c.resolution) + "\n  wrapping: " + yaml_vector(wrap) + "\n");
    const auto& p = *tree->get<Projector>("p");
    for (int k = 0; k < 300; ++k) {
      std::vector<double> x;
      Vector v(static_cast<Eigen::Index>(c.resolution.size()));
      for (size_t i = 0; i < c.resolution.size(); ++i) {
        x.push_back(rng.uniform(-20, 20));
        v[static_cast<Eigen::Index>(i)] = x.back();
      }
      Projection out;
      p.project(v, &out);
      ASSERT_EQ(out.indices, reference_indices(x, c.resolution, wrap, c.tilings, c.memory))
          << "tilings " << c.tilings << " memory " << c.memory << " input " << yaml_vector(x);
    }
  }
}

// The vector kernel (AVX2, where the processor has it) and the scalar kernels (GRL_NO_SIMD=1)
// against the independent implementation, for single inputs and for action variants (the
// shared-prefix path), with wrapping and non-wrapping dimensions and several tiling counts.
TEST(TileCoding, VectorAndScalarKernelsMatchTheIndependentImplementation) {
  struct Config {
    int tilings;
    int64_t memory;
    std::vector<double> resolution, wrapping;
  };
  const std::vector<Config> configs = {
      {16, 8388608, {0.31415, 3.1415, 3}, {6.283, 0, 0}},  // the pendulum experiment
      {5, 1024, {0.5, 0.25}, {20, 0}},                       // tilings not a multiple of 8
      {24, 67108864, {0.3, 0.2, 0.9, 1.1}, {0, 0, 0, 0}},
      {16, 1073741824, {1.0, 2.0}, {64, 0}},                 // a memory of 2^30
      {8, 65536, {0.5, 0.5, 0.5}, {0, 0, 8}},                // wrapping the variant dimension
  };
  for (const char* no_simd : {"0", "1"}) {
    setenv("GRL_NO_SIMD", no_simd, 1);
    Rng rng(23);
    for (const Config& c : configs) {
      auto tree = tile_coder("  tilings: " + std::to_string(c.tilings) + "\n  memory: " +
                             std::to_string(c.memory) + "\n  resolution: " + yaml_vector(c.resolution) +
                             "\n  wrapping: " + yaml_vector(c.wrapping) + "\n");
      const auto& p = *tree->get<Projector>("p");
      const Eigen::Index n = static_cast<Eigen::Index>(c.resolution.size());
      for (int k = 0; k < 200; ++k) {
        std::vector<double> x;
        Vector v(n);
        for (Eigen::Index i = 0; i < n; ++i) {
          // Mostly moderate inputs; sometimes huge or negative ones.
          x.push_back(k % 50 == 0 ? rng.uniform(-1e9, 1e9) : rng.uniform(-40, 40));
          v[i] = x.back();
        }
        Projection out;
        p.project(v, &out);
        ASSERT_EQ(out.indices, reference_indices(x, c.resolution, c.wrapping, c.tilings, c.memory))
            << "GRL_NO_SIMD=" << no_simd << " tilings " << c.tilings << " input " << yaml_vector(x);
        // The last dimension as three action variants.
        std::vector<Vector> actions(3, Vector(1));
        for (Vector& a : actions) a[0] = rng.uniform(-40, 40);
        std::vector<Projection> variants;
        p.project(v.head(n - 1), actions, &variants);
        for (size_t a = 0; a < actions.size(); ++a) {
          x.back() = actions[a][0];
          ASSERT_EQ(variants[a].indices, reference_indices(x, c.resolution, c.wrapping, c.tilings, c.memory))
              << "GRL_NO_SIMD=" << no_simd << " tilings " << c.tilings << " variant " << yaml_vector(x);
        }
      }
    }
  }
  unsetenv("GRL_NO_SIMD");
}

// A power-of-two memory without collision detection takes the vector kernel's batch path
// where the processor has AVX2; its projections are also cached, so the single projections
// after the batch come from the cache and are checked against a fresh projector as well.
TEST(TileCoding, ActionVariantsEqualProjectingTheJoinedInput) {
  for (const char* memory : {"100003", "8388608"}) {
    for (const char* safe : {"0", "1", "2"}) {
      const std::string params = std::string("  tilings: 16\n  memory: ") + memory + "\n  safe: " + safe +
                                 "\n  resolution: [0.31415, 3.1415, 3]\n  wrapping: [6.283, 0, 0]\n";
      auto tree = tile_coder(params);
      const auto& p = *tree->get<Projector>("p");
      Vector obs(2);
      obs << 2.5, -7.0;
      std::vector<Vector> actions = {Vector::Constant(1, -3), Vector::Constant(1, 0),
                                     Vector::Constant(1, 3)};
      std::vector<Projection> out;
      p.project(obs, actions, &out);
      ASSERT_GE(out.size(), 3u);
      for (size_t k = 0; k < 3; ++k) {
        auto fresh = tile_coder(params);
        const auto expected = indices(*fresh->get<Projector>("p"), {2.5, -7.0, actions[k][0]});
        EXPECT_EQ(out[k].indices, expected) << "memory " << memory << " safe " << safe << " action " << k;
        EXPECT_EQ(indices(p, {2.5, -7.0, actions[k][0]}), expected)
            << "memory " << memory << " safe " << safe << " action " << k;
      }
      // A variant of the wrong size is an error that names both sizes.
      const std::vector<Vector> bad = {Vector::Constant(2, 0)};
      try {
        p.project(obs, bad, &out);
        ADD_FAILURE() << "no error for a 4-dimensional input";
      } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("input has 4 dimensions but 'resolution' has 3"), std::string::npos)
            << e.what();
      }
    }
  }
}

TEST(TileCoding, RepeatedAndInterleavedInputsGiveTheSameIndicesAsAFreshProjector) {
  // More distinct inputs than the projection cache holds, in an interleaved order.
  const std::string params =
      "  tilings: 16\n  memory: 8388608\n"
      "  resolution: [0.31415, 3.1415, 3]\n  wrapping: [6.283, 0, 0]\n";
  auto tree = tile_coder(params);
  const auto& p = *tree->get<Projector>("p");
  std::vector<std::vector<int64_t>> expected;
  for (int v = 0; v < 12; ++v) {
    auto fresh = tile_coder(params);
    expected.push_back(indices(*fresh->get<Projector>("p"), {0.1 * v, 1.0, v % 3 - 1.0}));
  }
  for (int k = 0; k < 100; ++k) {
    const int v = (k * 7) % 12;
    ASSERT_EQ(indices(p, {0.1 * v, 1.0, v % 3 - 1.0}), expected[static_cast<size_t>(v)])
        << "call " << k;
  }
  // Inputs one ulp apart on either side of a tile boundary are not confused.
  const double scale = 16 / 0.31415;
  double edge = 5 / scale;
  while (std::floor(edge * scale) < 5) edge = std::nextafter(edge, kInf);
  const double below = std::nextafter(edge, -kInf);
  const auto a = indices(p, {below, 1.0, 0.0}), b = indices(p, {edge, 1.0, 0.0});
  EXPECT_NE(a, b);
  auto fresh_a = tile_coder(params), fresh_b = tile_coder(params);
  EXPECT_EQ(a, indices(*fresh_a->get<Projector>("p"), {below, 1.0, 0.0}));
  EXPECT_EQ(b, indices(*fresh_b->get<Projector>("p"), {edge, 1.0, 0.0}));
  EXPECT_EQ(indices(p, {below, 1.0, 0.0}), a);
}

TEST(TileCoding, ResetClearsCollisionClaims) {
  const std::string params = "  tilings: 4\n  memory: 16\n  safe: 1\n  resolution: [1]\n";
  // Find an input B whose indices depend on whether A claimed slots first.
  auto claimed_first = [&](double a, double b) {
    auto tree = tile_coder(params);
    indices(*tree->get<Projector>("p"), {a});
    return indices(*tree->get<Projector>("p"), {b});
  };
  auto alone = [&](double b) {
    auto tree = tile_coder(params);
    return indices(*tree->get<Projector>("p"), {b});
  };
  double b = 0;
  for (double candidate = 5.5; candidate < 200; candidate += 1) {
    if (claimed_first(0.5, candidate) != alone(candidate)) {
      b = candidate;
      break;
    }
  }
  ASSERT_NE(b, 0) << "no colliding input found";
  auto tree = tile_coder(params);
  auto* p = tree->get<Projector>("p");
  indices(*p, {0.5});
  EXPECT_EQ(indices(*p, {b}), claimed_first(0.5, b));
  p->reset(1);
  EXPECT_EQ(indices(*p, {b}), alone(b));
}

TEST(TileCoding, ExtremeInputsStayInsideTheMemory) {
  auto tree =
      tile_coder("  tilings: 16\n  memory: 1000\n  resolution: [0.1, 1]\n  wrapping: [0, 0]\n");
  const auto& p = *tree->get<Projector>("p");
  for (double x : {kNaN, kInf, -kInf, 1e300, -1e300}) {
    const auto idx = indices(p, {x, 0.5});
    ASSERT_EQ(idx.size(), 16u);
    for (int64_t i : idx) EXPECT_TRUE(i >= 0 && i < 1000) << x;
  }
  Projection out;
  Vector wrong(3);
  wrong << 1, 2, 3;
  EXPECT_THROW(p.project(wrong, &out), ConfigError);
}

}  // namespace
}  // namespace grl
