// trace/enumerated/replacing and trace/enumerated/accumulating (algorithm facts B.3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "grl/core/rng.h"
#include "grl/traces/trace.h"
#include "support/test_util.h"

namespace grl {
namespace {

constexpr double kGammaLambda = 0.97 * 0.65;  // 0.6305

std::unique_ptr<ConfigTree> trace(const std::string& kind) {
  return testing::build("t: {type: trace/enumerated/" + kind + "}\n");
}

Projection binary(std::vector<int64_t> indices) {
  Projection p;
  p.set_index(indices.size());
  std::copy(indices.begin(), indices.end(), p.indices.begin());
  return p;
}

// Entries from oldest to newest, identified by their first valid index.
std::vector<const TraceEntry*> entries(const Trace& t) {
  std::vector<const TraceEntry*> out;
  for (size_t i = 0; i < t.size(); ++i) out.push_back(&t.entry(i));
  return out;
}

// Weight of the entry holding `index` (NaN if none).
double weight_of(const Trace& t, int64_t index) {
  for (size_t i = 0; i < t.size(); ++i)
    for (int64_t k : t.entry(i).projection.indices)
      if (k == index) return t.entry(i).weight;
  return kNaN;
}

TEST(ReplacingTrace, KeepsNineEntriesAtGammaLambda06305) {
  auto tree = trace("replacing");
  auto* t = tree->get<Trace>("t");
  ASSERT_NE(t, nullptr);
  for (int k = 0; k < 30; ++k) {
    t->add(binary({10 * k, 10 * k + 1}), kGammaLambda);
    // (gamma lambda)^n >= 0.01 for n <= 9.
    EXPECT_EQ(t->size(), static_cast<size_t>(std::min(k + 1, 9))) << "after " << k + 1 << " adds";
  }
  // Newest entry weight 1; an entry k steps older has weight (gamma lambda)^k.
  EXPECT_DOUBLE_EQ(weight_of(*t, 290), 1.0);
  EXPECT_NEAR(weight_of(*t, 280), kGammaLambda, 1e-15);
  // The oldest kept entry is the one added 8 adds before the newest: weight (gl)^8 = 0.0251,
  // so a SARSA update (which multiplies by (gl) once more) gives it (gl)^9 = 0.0158.
  EXPECT_NEAR(weight_of(*t, 210), std::pow(kGammaLambda, 8), 1e-14);
  EXPECT_NEAR(std::pow(kGammaLambda, 9), 0.0158, 1e-4);
  EXPECT_TRUE(std::isnan(weight_of(*t, 200)));  // dropped
  // Stored decays.
  for (const TraceEntry* e : entries(*t)) EXPECT_DOUBLE_EQ(e->decay, kGammaLambda);
}

TEST(AccumulatingTrace, KeepsNineteenEntriesAtGammaLambda06305) {
  auto tree = trace("accumulating");
  auto* t = tree->get<Trace>("t");
  for (int k = 0; k < 40; ++k) t->add(binary({k}), kGammaLambda);
  // (gamma lambda)^n >= 0.0001 for n <= 19.
  EXPECT_EQ(t->size(), 19u);
  EXPECT_DOUBLE_EQ(weight_of(*t, 39), 1.0);
  EXPECT_NEAR(weight_of(*t, 21), std::pow(kGammaLambda, 18), 1e-15);
  EXPECT_TRUE(std::isnan(weight_of(*t, 20)));
}

TEST(EnumeratedTrace, ClearedWhenTheDecayIsBelowTheThreshold) {
  for (const char* kind : {"replacing", "accumulating"}) {
    auto tree = trace(kind);
    auto* t = tree->get<Trace>("t");
    for (int k = 0; k < 5; ++k) t->add(binary({k}), 0.9);
    ASSERT_EQ(t->size(), 5u);
    // lambda = 0: decay 0 clears the trace; only the new entry remains.
    t->add(binary({100}), 0.0);
    ASSERT_EQ(t->size(), 1u) << kind;
    EXPECT_EQ(t->entry(0).projection.indices, std::vector<int64_t>{100});
    EXPECT_DOUBLE_EQ(t->entry(0).weight, 1.0);
    t->add(binary({101}), 0.0);
    EXPECT_EQ(t->size(), 1u);
    t->clear();
    EXPECT_EQ(t->size(), 0u);
  }
  // Between the two thresholds (0.0001 <= decay < 0.01) only the replacing trace clears.
  auto r = trace("replacing"), a = trace("accumulating");
  for (auto* t : {r->get<Trace>("t"), a->get<Trace>("t")}) {
    t->add(binary({1}), 0.9);
    t->add(binary({2}), 0.9);
    t->add(binary({3}), 0.005);
  }
  EXPECT_EQ(r->get<Trace>("t")->size(), 1u);
  // The accumulating trace keeps the older entries (total decay 0.9 * 0.9 * 0.005 = 0.00405 is
  // above 0.0001): weights 0.005 and 0.9 * 0.005 = 0.0045.
  auto* acc = a->get<Trace>("t");
  EXPECT_EQ(acc->size(), 3u);
  EXPECT_NEAR(weight_of(*acc, 2), 0.005, 1e-15);
  EXPECT_NEAR(weight_of(*acc, 1), 0.0045, 1e-15);
}

TEST(ReplacingTrace, RemovesSharedIndicesFromOlderEntries) {
  auto tree = trace("replacing");
  auto* t = tree->get<Trace>("t");
  t->add(binary({1, 2, 3, 4}), 0.5);
  t->add(binary({3, 4, 5, 6}), 0.5);
  t->add(binary({6, 7, 1, 8}), 0.5);
  ASSERT_EQ(t->size(), 3u);
  const int64_t X = Projection::kInvalid;
  // A feature keeps only its latest occurrence.
  EXPECT_EQ(t->entry(0).projection.indices, (std::vector<int64_t>{X, 2, X, X}));
  EXPECT_EQ(t->entry(1).projection.indices, (std::vector<int64_t>{3, 4, 5, X}));
  EXPECT_EQ(t->entry(2).projection.indices, (std::vector<int64_t>{6, 7, 1, 8}));
  EXPECT_DOUBLE_EQ(t->entry(0).weight, 0.25);
  EXPECT_DOUBLE_EQ(t->entry(1).weight, 0.5);
  EXPECT_DOUBLE_EQ(t->entry(2).weight, 1.0);
  // Eligibility per feature = sum over entries holding it of weight: at most 1 for replacing.
  std::map<int64_t, double> eligibility;
  for (const TraceEntry* e : entries(*t))
    for (int64_t k : e->projection.indices)
      if (k != X) eligibility[k] += e->weight;
  for (const auto& [k, e] : eligibility) EXPECT_LE(e, 1.0) << "feature " << k;
  EXPECT_DOUBLE_EQ(eligibility[1], 1.0);
  EXPECT_DOUBLE_EQ(eligibility[3], 0.5);
  EXPECT_DOUBLE_EQ(eligibility[2], 0.25);
}

// Clearing (at every episode start, and at every add with lambda = 0) must also forget which
// entry held an index: the next entries reuse the same ring slots, and a stale record would make
// a later projection remove indices from the wrong entry.
TEST(ReplacingTrace, ClearingForgetsWhichEntryHeldAnIndex) {
  auto tree = trace("replacing");
  auto* t = tree->get<Trace>("t");
  for (int64_t round = 0; round < 40; ++round) {
    const int64_t base = 1000 * round;
    std::vector<int64_t> first, second;
    for (int64_t k = 0; k < 50; ++k) {
      first.push_back(base + k);
      second.push_back(base + 50 + k);
    }
    t->add(binary(first), 0.5);
    if (round % 2 == 0) {
      t->clear();
    } else {
      t->add(binary({base + 100}), 0.0);  // below the threshold: clears, then holds one entry
      t->add(binary({base + 101}), 0.5);  // which this add drops again
      ASSERT_EQ(t->size(), 1u);
      t->clear();
    }
    t->add(binary(second), 0.5);
    t->add(binary(first), 0.5);  // shares nothing with `second`
    ASSERT_EQ(t->size(), 2u);
    EXPECT_EQ(t->entry(0).projection.indices, second) << "round " << round;
    EXPECT_EQ(t->entry(1).projection.indices, first) << "round " << round;
    t->clear();
  }
}

// An add with decay 0 (which clears) followed by ordinary ones: the head that was added with
// decay 0 is dropped, and the queue then keeps its usual length (dividing the product of the
// decays by that 0 would make it NaN, and no entry would ever be dropped again).
TEST(ReplacingTrace, DecayZeroThenOrdinaryDecaysKeepsTheQueueShort) {
  for (const char* kind : {"replacing", "accumulating"}) {
    auto tree = trace(kind), fresh_tree = trace(kind);
    auto* t = tree->get<Trace>("t");
    auto* fresh = fresh_tree->get<Trace>("t");
    t->add(binary({1}), 0.0);
    for (int k = 0; k < 100; ++k) {
      t->add(binary({10 + k}), kGammaLambda);
      fresh->add(binary({10 + k}), kGammaLambda);
    }
    EXPECT_EQ(t->size(), fresh->size()) << kind;
    EXPECT_EQ(fresh->size(), std::string(kind) == "replacing" ? 9u : 19u) << kind;
  }
}

TEST(AccumulatingTrace, KeepsSharedIndicesSoEligibilitiesAdd) {
  auto tree = trace("accumulating");
  auto* t = tree->get<Trace>("t");
  t->add(binary({1, 2}), 0.5);
  t->add(binary({2, 3}), 0.5);
  t->add(binary({2, 1}), 0.5);
  ASSERT_EQ(t->size(), 3u);
  EXPECT_EQ(t->entry(0).projection.indices, (std::vector<int64_t>{1, 2}));
  double e2 = 0;
  for (const TraceEntry* e : entries(*t))
    for (int64_t k : e->projection.indices) e2 += k == 2 ? e->weight : 0;
  EXPECT_DOUBLE_EQ(e2, 0.25 + 0.5 + 1.0);
}

TEST(EnumeratedTrace, ManyEntriesGrowTheQueueWithoutLosingOrder) {
  // decay 0.999: thousands of entries before the accumulating cutoff; the ring must grow.
  auto tree = trace("accumulating");
  auto* t = tree->get<Trace>("t");
  for (int k = 0; k < 3000; ++k) t->add(binary({k}), 0.999);
  ASSERT_EQ(t->size(), 3000u);  // 0.999^3000 = 0.0497 > 0.0001
  for (size_t i = 0; i < t->size(); ++i) {
    ASSERT_EQ(t->entry(i).projection.indices[0], static_cast<int64_t>(i));
    ASSERT_NEAR(t->entry(i).weight, std::pow(0.999, 2999 - static_cast<double>(i)), 1e-9);
  }
  // A reset clears it.
  t->reset(0);
  EXPECT_EQ(t->size(), 0u);
}

// runs() yields the entries of entry(i), in the same order, as at most two contiguous runs: while
// the ring wraps around, after it grows, and after a clear.
TEST(EnumeratedTrace, RunsAreTheEntriesInOrder) {
  for (const char* kind : {"replacing", "accumulating"}) {
    SCOPED_TRACE(kind);
    auto tree = trace(kind);
    auto* t = tree->get<Trace>("t");
    bool wrapped = false;
    for (int k = 0; k < 200; ++k) {
      // Decays 0.6305 keep 9 entries in a ring of 16; every 50 adds a run of decay 0.97 grows
      // the queue (and the ring), and add 120 clears it.
      const double decay = k == 120 ? 0.0 : (k % 50 < 25 ? kGammaLambda : 0.97);
      t->add(binary({k, 1000 + k}), decay);
      const Trace::Runs r = t->runs();
      ASSERT_EQ(r.first_size + r.second_size, t->size()) << "after " << k + 1 << " adds";
      ASSERT_EQ(r.first_size == 0, t->size() == 0);
      wrapped = wrapped || r.second_size > 0;
      for (size_t i = 0; i < t->size(); ++i) {
        const TraceEntry* e = i < r.first_size ? r.first + i : r.second + (i - r.first_size);
        ASSERT_EQ(e, &t->entry(i)) << "entry " << i << " after " << k + 1 << " adds";
      }
    }
    EXPECT_TRUE(wrapped) << "the ring never wrapped around";
    t->clear();
    const Trace::Runs r = t->runs();
    EXPECT_EQ(r.first_size + r.second_size, 0u);
  }
}

// The definition of the enumerated traces written out directly (every entry searched for every
// incoming index), to check the trace's bookkeeping against: the same entries, indices, weights
// and decays, bit for bit.
struct ModelTrace {
  bool replacing;
  double threshold;
  std::vector<TraceEntry> entries;
  double total = 1.0;

  void add(const Projection& p, double decay) {
    if (decay < threshold) {
      entries.clear();
      total = 1.0;
    }
    const bool remove = replacing && p.kind == Projection::Kind::kIndex;
    for (TraceEntry& e : entries) {
      e.weight *= decay;
      if (!remove || e.projection.kind != Projection::Kind::kIndex) continue;
      Projection& old = e.projection;
      double before = 0, after = 0;
      for (size_t j = 0; j < old.indices.size(); ++j) {
        if (old.indices[j] == Projection::kInvalid) continue;
        const double w2 = old.weights.empty() ? 1.0 : old.weights[j] * old.weights[j];
        before += w2;
        if (std::find(p.indices.begin(), p.indices.end(), old.indices[j]) != p.indices.end()) {
          old.indices[j] = Projection::kInvalid;
        } else {
          after += w2;
        }
      }
      if (!old.weights.empty() && after < before)
        e.weight *= std::max(after, 0.001) / std::max(before, 0.001);
    }
    TraceEntry fresh;
    fresh.projection.assign(p);
    fresh.weight = 1.0;
    fresh.decay = decay;
    entries.push_back(fresh);
    total *= decay;
    while (total < threshold && entries.size() > 1) {
      const double head_decay = entries.front().decay;
      entries.erase(entries.begin());
      if (head_decay > 0) {
        total /= head_decay;
      } else {  // a head added with decay 0: the product of the remaining decays
        total = 1.0;
        for (const TraceEntry& e : entries) total *= e.decay;
      }
    }
  }
};

void expect_same(const Trace& t, const ModelTrace& m, int step) {
  ASSERT_EQ(t.size(), m.entries.size()) << "after add " << step;
  for (size_t i = 0; i < t.size(); ++i) {
    const TraceEntry& a = t.entry(i);
    const TraceEntry& b = m.entries[i];
    ASSERT_EQ(a.projection.kind, b.projection.kind) << "entry " << i << " after add " << step;
    ASSERT_EQ(a.projection.indices, b.projection.indices) << "entry " << i << " after add " << step;
    ASSERT_EQ(a.projection.weights, b.projection.weights) << "entry " << i << " after add " << step;
    ASSERT_EQ(a.weight, b.weight) << "entry " << i << " after add " << step;
    ASSERT_EQ(a.decay, b.decay) << "entry " << i << " after add " << step;
  }
}

// Random projections over a small feature range, so that consecutive projections share many
// indices and repeat indices within themselves; decays mostly near gamma*lambda, sometimes below
// the thresholds (which clear), sometimes near 1 (which grow the queue).
// With drift > 0 the 60 features move up by `drift` every step (as the tiles of a moving state do)
// and no decay is low enough to clear the trace (only the rare explicit clears do).
void compare_with_model(const char* kind, bool replacing, bool mixed, uint64_t seed, int64_t drift = 0) {
  auto tree = trace(kind);
  auto* t = tree->get<Trace>("t");
  ModelTrace m{replacing, replacing ? 0.01 : 0.0001, {}};
  Rng rng(seed);
  for (int step = 0; step < (drift > 0 ? 30000 : 4000); ++step) {
    Projection p;
    const double kind_draw = rng.uniform();
    if (mixed && kind_draw < 0.05) {
      p.set_dense(4);
      for (Eigen::Index k = 0; k < 4; ++k) p.dense[k] = rng.uniform();
    } else {
      const size_t n = 1 + rng.integer(16);
      const bool weights = mixed && kind_draw < 0.25;
      if (weights) {
        p.set_weighted(n);
      } else {
        p.set_index(n);
      }
      for (size_t j = 0; j < n; ++j) {
        p.indices[j] = rng.uniform() < 0.03 ? Projection::kInvalid : drift * step + static_cast<int64_t>(rng.integer(60));
        if (weights) p.weights[j] = rng.uniform(0.1, 1.0);
      }
    }
    const double d = rng.uniform();
    const double decay = drift > 0 ? (d < 0.1 ? 0.999 : 0.6305)
                                   : d < 0.01 ? 0.0 : d < 0.02 ? 0.005 : d < 0.2 ? 0.999 : 0.6305;
    t->add(p, decay);
    m.add(p, decay);
    ASSERT_NO_FATAL_FAILURE(expect_same(*t, m, step));
    if (rng.uniform() < 0.002) {
      t->clear();
      m.entries.clear();
      m.total = 1.0;
    }
  }
}

TEST(ReplacingTrace, MatchesTheDefinitionOnRandomBinaryProjections) {
  for (uint64_t seed : {1, 2, 3}) compare_with_model("replacing", true, false, seed);
}

TEST(ReplacingTrace, MatchesTheDefinitionOnMixedProjections) {
  for (uint64_t seed : {4, 5, 6}) compare_with_model("replacing", true, true, seed);
}

// Drifting features: the indices of departed entries are rarely seen again, so their owner
// records (tombstones) fill the owner table, which is rebuilt many times, while newer entries
// still share indices with the live ones.
TEST(ReplacingTrace, MatchesTheDefinitionWhileDepartedEntriesFillTheOwnerTable) {
  for (int64_t drift : {1, 3}) {
    compare_with_model("replacing", true, false, 9, drift);
    compare_with_model("replacing", true, true, 10, drift);
  }
}

TEST(AccumulatingTrace, MatchesTheDefinitionOnRandomProjections) {
  for (uint64_t seed : {7, 8}) compare_with_model("accumulating", false, true, seed);
}

}  // namespace
}  // namespace grl
