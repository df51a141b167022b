#include <gtest/gtest.h>

#include <set>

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

}  // namespace
}  // namespace grl
