// SparseMap (include/grl/core/sparse_map.h) against std::unordered_map.
#include "grl/core/sparse_map.h"

#include <gtest/gtest.h>

#include <unordered_map>
#include <vector>

#include "grl/core/rng.h"

namespace grl {
namespace {

TEST(SparseMap, InsertAndFind) {
  SparseMap<double> m;
  EXPECT_EQ(m.size(), 0u);
  EXPECT_EQ(m.find(5), nullptr);
  bool created = false;
  m.insert(5, 1.5, &created) += 1;
  EXPECT_TRUE(created);
  ASSERT_NE(m.find(5), nullptr);
  EXPECT_DOUBLE_EQ(*m.find(5), 2.5);
  // Inserting an existing key keeps its value.
  EXPECT_DOUBLE_EQ(m.insert(5, 100, &created), 2.5);
  EXPECT_FALSE(created);
  int calls = 0;
  m.insert_with(5, [&] {
    ++calls;
    return 0.0;
  });
  EXPECT_EQ(calls, 0);  // make() only runs for new keys
  m.insert_with(6, [&] {
    ++calls;
    return 7.0;
  });
  EXPECT_EQ(calls, 1);
  EXPECT_DOUBLE_EQ(*m.find(6), 7.0);
  EXPECT_EQ(m.size(), 2u);
  // Key 0 and large keys are ordinary keys.
  m.insert(0, -1);
  m.insert(int64_t(1) << 40, 3);
  EXPECT_DOUBLE_EQ(*m.find(0), -1.0);
  EXPECT_DOUBLE_EQ(*m.find(int64_t(1) << 40), 3.0);
}

TEST(SparseMap, GrowsAndKeepsEverythingLikeAnUnorderedMap) {
  SparseMap<double> m;
  const size_t initial = m.capacity();
  std::unordered_map<int64_t, double> ref;
  Rng rng(1);
  for (int k = 0; k < 50000; ++k) {
    const int64_t key = static_cast<int64_t>(rng.integer(200000));
    const double v = rng.uniform();
    m.insert(key, 0.0) += v;
    ref[key] += v;
    ASSERT_LE(2 * m.size(), m.capacity());  // load factor at most 1/2
  }
  EXPECT_GT(m.capacity(), initial);
  EXPECT_EQ(m.size(), ref.size());
  for (const auto& [key, value] : ref) {
    const double* found = m.find(key);
    ASSERT_NE(found, nullptr) << key;
    ASSERT_EQ(*found, value) << key;
  }
  size_t visited = 0;
  m.for_each([&](int64_t key, double value) {
    ++visited;
    EXPECT_EQ(ref.at(key), value);
  });
  EXPECT_EQ(visited, ref.size());
  // Absent keys.
  for (int64_t key = 200000; key < 201000; ++key) ASSERT_EQ(m.find(key), nullptr);
  EXPECT_EQ(m.bytes(), (m.capacity() + SparseMap<double>::kSinks) * sizeof(std::pair<int64_t, double>));
  m.clear();
  EXPECT_EQ(m.size(), 0u);
  EXPECT_EQ(m.find(ref.begin()->first), nullptr);
}

// The table is at most an eighth full while it has fewer than 2^20 slots, and at most a quarter
// full from then on; it doubles only when it must, so it never holds more than 16 (small) or 8
// (large) slots per key once it has grown.
TEST(SparseMap, AnEighthFullWhileSmallAQuarterFullWhenLarge) {
  SparseMap<double> m;
  constexpr size_t kLarge = size_t(1) << 20;
  size_t grew = 0;
  for (int64_t key = 0; key < 400000; ++key) {
    const size_t before = m.capacity();
    m.insert(key * 7919, 1.0);
    const size_t c = m.capacity();
    ASSERT_LE(m.size() * (c < kLarge ? 8 : 4), c) << "after " << m.size() << " keys";
    if (c != before) {
      ++grew;
      ASSERT_EQ(c, 2 * before);
      // It had to: one more key would have made the smaller table too full.
      ASSERT_GT(m.size() * (before < kLarge ? 8 : 4), before) << "after " << m.size() << " keys";
      ASSERT_LE(c, m.size() * (c <= kLarge ? 16 : 8)) << "after " << m.size() << " keys";
    }
  }
  EXPECT_EQ(m.capacity(), size_t(1) << 21);  // 400,000 keys: a quarter of 2^21 holds them
  EXPECT_GT(grew, 8u);
}

// Positions from locate() and the sinks after the table: adding at a sink changes no key's
// value, and the sinks are never visited as keys, also after the table grew.
TEST(SparseMap, AddingAtPositionsMovesTheirKeysAndSinksMoveNothing) {
  SparseMap<double> m;
  const int64_t keys[] = {5, 17, 5000, 123456};
  std::vector<uint32_t> positions;
  m.reserve(4);
  const uint64_t epoch = m.epoch();
  for (int64_t k : keys) positions.push_back(static_cast<uint32_t>(m.locate(k, [k] { return double(k); })));
  EXPECT_EQ(m.epoch(), epoch);  // reserve() made room: no rebuild
  // The sinks are sink_step() apart, after every key's position, and distinct.
  for (size_t j = 0; j < SparseMap<double>::kSinks; ++j) {
    EXPECT_EQ(m.sink(j), m.sink() + j * m.sink_step());
    for (size_t i = 0; i < 4; ++i) EXPECT_GT(m.sink(j), positions[i]);
    positions.push_back(static_cast<uint32_t>(m.sink(j)));
  }
  EXPECT_EQ(m.position_end(), m.sink(SparseMap<double>::kSinks - 1) + 1);
  for (size_t i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(m.value_at(positions[i]), double(keys[i]));
  m.add_at(positions.data(), positions.size(), 0.5);
  m.add_at(positions.data(), positions.size(), 0.25);
  for (int64_t k : keys) EXPECT_DOUBLE_EQ(*m.find(k), double(k) + 0.75) << k;
  EXPECT_EQ(m.size(), 4u);
  size_t visited = 0;
  m.for_each([&](int64_t key, double value) {
    ++visited;
    EXPECT_DOUBLE_EQ(value, double(key) + 0.75);
  });
  EXPECT_EQ(visited, 4u);
  // Grow well past the first table: the keys move, their values stay, the sinks follow.
  for (int64_t k = 1000000; k < 1005000; ++k) m.insert(k, 1.0);
  EXPECT_NE(m.epoch(), epoch);
  std::vector<uint32_t> sinks;
  for (size_t j = 0; j < SparseMap<double>::kSinks; ++j) sinks.push_back(static_cast<uint32_t>(m.sink(j)));
  m.add_at(sinks.data(), sinks.size(), 100.0);
  for (int64_t k : keys) EXPECT_DOUBLE_EQ(*m.find(k), double(k) + 0.75) << k;
  visited = 0;
  m.for_each([&](int64_t key, double value) {
    ++visited;
    if (key >= 1000000) {
      EXPECT_DOUBLE_EQ(value, 1.0) << key;
    }
  });
  EXPECT_EQ(visited, 5004u);
}

// sums<N> gives each total as sum() does, bit for bit: present and absent keys, probes past the
// home slot (a small, crowded table), and the per-key path for negative keys, keys beyond the
// limit (the first one reported) and limits that are not powers of two.
TEST(SparseMap, BatchSumsEqualSumForEachArray) {
  SparseMap<double> m(4);  // 16 slots: many keys miss their home slot once it has grown
  Rng rng(5);
  for (int i = 0; i < 300; ++i) m.insert(static_cast<int64_t>(rng.uniform(0, 1) * 4096), rng.uniform(-1, 1));
  auto init = [](int64_t k) { return 1e-3 * static_cast<double>(k); };
  for (int round = 0; round < 500; ++round) {
    const uint64_t limit = round % 4 == 3 ? 4000 : 4096;
    int64_t a[16], b[16], c[16], d[16];
    int64_t* arrays[4] = {a, b, c, d};
    for (int64_t* keys : arrays)
      for (int j = 0; j < 16; ++j) keys[j] = static_cast<int64_t>(rng.uniform(0, 1) * 4096);
    if (round % 5 == 4) b[3] = -1;
    if (round % 7 == 6) c[9] = 5000, d[2] = 4100;
    const int64_t* keys[4] = {a, b, c, d};
    double totals[4];
    int64_t bad = -1;
    m.sums<4>(keys, 16, init, limit, &bad, totals);
    int64_t expected_bad = -1;
    for (int k = 0; k < 4; ++k) EXPECT_EQ(totals[k], m.sum(keys[k], 16, init, limit, &expected_bad)) << round;
    EXPECT_EQ(bad, expected_bad) << round;
    m.sums<2>(keys, 16, init, limit, nullptr, totals);
    EXPECT_EQ(totals[1], m.sum(b, 16, init, limit)) << round;
  }
}

TEST(SparseMap, AllBelowPowerOfTwoChecksEveryKeyAtOnce) {
  const int64_t ok[] = {0, 5, 1023, 512};
  const int64_t high[] = {0, 5, 1024, 512};
  const int64_t removed[] = {0, -1, 3, 512};
  EXPECT_TRUE(SparseMap<double>::all_below_power_of_two(ok, 4, 1024));
  EXPECT_FALSE(SparseMap<double>::all_below_power_of_two(high, 4, 1024));
  EXPECT_FALSE(SparseMap<double>::all_below_power_of_two(removed, 4, 1024));
  EXPECT_FALSE(SparseMap<double>::all_below_power_of_two(ok, 4, 1500));  // not a power of two
  EXPECT_TRUE(SparseMap<double>::all_below_power_of_two(ok, 0, 1));
}

// locate_all gives the positions locate() gives, inserting absent keys with make(key), and
// the sum of the values in key order.
TEST(SparseMap, LocateAllEqualsLocatingEachKey) {
  SparseMap<double> a(4), b(4);
  Rng rng(8);
  auto make = [](int64_t k) { return 0.25 * static_cast<double>(k); };
  for (int round = 0; round < 300; ++round) {
    int64_t keys[16];
    for (int64_t& k : keys) k = static_cast<int64_t>(rng.uniform(0, 1) * 2000);
    a.reserve(16);
    b.reserve(16);
    uint32_t pa[16];
    const double sum = a.locate_all(keys, 16, pa, make);
    double expected = 0;
    for (int j = 0; j < 16; ++j) {
      const size_t p = b.locate(keys[j], [&] { return make(keys[j]); });
      ASSERT_EQ(pa[j], p) << round;
      expected += b.value_at(p);
    }
    ASSERT_EQ(sum, expected) << round;
    a.add_at(pa, 16, 0.5);
    b.add_at(pa, 16, 0.5);
  }
  EXPECT_EQ(a.size(), b.size());
}

TEST(SparseMap, SumUsesInitForAbsentKeysAndSkipsNegativeOnes) {
  SparseMap<double> m;
  m.insert(1, 10);
  m.insert(2, 20);
  const int64_t keys[] = {1, 2, 3, -1, 1};
  auto init = [](int64_t k) { return 0.5 * static_cast<double>(k); };
  EXPECT_DOUBLE_EQ(m.sum(keys, 5, init), 10 + 20 + 1.5 + 10);
  EXPECT_EQ(m.size(), 2u);  // sum does not insert
  EXPECT_EQ(m.find(3), nullptr);
}

TEST(SparseMap, SumReportsTheFirstKeyOutsideTheLimitAndSkipsIt) {
  SparseMap<double> m;
  m.insert(1, 10);
  m.insert(9, 90);
  auto init = [](int64_t) { return 1.0; };
  const int64_t keys[] = {1, -1, 12, 9, -3, 10};
  int64_t bad = -1;
  // 12, -3 and 10 are outside [0, 10); -1 is the removed mark and is not reported.
  EXPECT_DOUBLE_EQ(m.sum(keys, 6, init, 10, &bad), 10 + 90);
  EXPECT_EQ(bad, 12);
  bad = -1;
  EXPECT_DOUBLE_EQ(m.sum(keys, 4, init, 13, &bad), 10 + 1 + 90);
  EXPECT_EQ(bad, -1);
  const int64_t negative[] = {-3};
  EXPECT_DOUBLE_EQ(m.sum(negative, 1, init, 13, &bad), 0);
  EXPECT_EQ(bad, -3);
}

TEST(SparseMap, AddInsertsInitThenAdds) {
  SparseMap<double> m;
  m.insert(1, 10);
  const int64_t keys[] = {1, 4, -1, 4};
  m.add(keys, 4, 2.0, [](int64_t k) { return 100.0 * static_cast<double>(k); });
  EXPECT_DOUBLE_EQ(*m.find(1), 12.0);
  EXPECT_DOUBLE_EQ(*m.find(4), 404.0);  // init 400, then + 2 twice
  EXPECT_EQ(m.size(), 2u);
  // Many adds across growth.
  SparseMap<double> big;
  std::unordered_map<int64_t, double> ref;
  Rng rng(2);
  std::vector<int64_t> batch(16);
  for (int k = 0; k < 5000; ++k) {
    for (int64_t& key : batch) key = static_cast<int64_t>(rng.integer(1u << 26));
    big.add(batch.data(), batch.size(), 0.25,
            [](int64_t key) { return static_cast<double>(key % 7); });
    for (int64_t key : batch) {
      auto [it, inserted] = ref.emplace(key, static_cast<double>(key % 7));
      it->second += 0.25;
    }
    ASSERT_EQ(big.sum(batch.data(), batch.size(), [](int64_t) { return -1e9; }), [&] {
      double s = 0;
      for (int64_t key : batch) s += ref.at(key);
      return s;
    }());
  }
  EXPECT_EQ(big.size(), ref.size());
}

}  // namespace
}  // namespace grl
