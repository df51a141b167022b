// projector/tile_coding (algorithm facts B.1): hashed tile coding after Sutton's tiles, with
// asymmetric offsets and a MurmurHash2-style hash of the integer tile coordinates.
#include <algorithm>
#include <array>
#include <atomic>
#include <climits>
#include <thread>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "grl/core/sparse_map.h"
#include "grl/core/text.h"
#include "grl/projectors/projector.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define GRL_TILE_CODING_SIMD 1
#include <immintrin.h>
#else
#define GRL_TILE_CODING_SIMD 0
#endif

namespace grl {
namespace {

class TileCodingProjector : public Projector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("tilings", "Number of tilings", 16).range(1, 4096));
    config->push_back(CRP::Int("memory", "int.memory", "Hash table size", 8388608).range(1, INT_MAX));
    config->push_back(CRP::Int("safe", "Collision detection (0=off, 1=claim on write, 2=claim always)", 0).range(0, 2));
    config->push_back(CRP::Vec("resolution", "Size of a single tile", Vector()));
    config->push_back(CRP::Vec("wrapping", "vector.wrapping",
                               "Wrapping boundaries (must be multiple of resolution)", Vector()));
  }

  void configure(Configuration& config) override {
    tilings_ = config.get<int>("tilings");
    memory_ = config.get<int64_t>("memory");
    safe_ = config.get<int>("safe");
    const Vector resolution = config.get<Vector>("resolution");
    Vector wrapping = config.get<Vector>("wrapping");
    if (resolution.size() == 0) throw ConfigError("'resolution' is empty: give one tile size per input dimension", path());
    if (wrapping.size() == 0) wrapping = Vector::Zero(resolution.size());
    if (wrapping.size() != resolution.size()) {
      throw ConfigError("'wrapping' has " + std::to_string(wrapping.size()) +
                            " elements but 'resolution' has " + std::to_string(resolution.size()),
                        path());
    }
    const Eigen::Index n = resolution.size();
    scale_.resize(n);
    wrap_.assign(static_cast<size_t>(n), 0);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!(resolution[i] > 0))
        throw ConfigError("'resolution' must be positive, found " + text::format_vector(resolution), path());
      scale_[i] = tilings_ / resolution[i];
      const double w = wrapping[i] * scale_[i];
      const double rounded = std::round(w);
      if (std::fabs(w - rounded) > 0.001) {
        throw ConfigError("wrapping " + text::format_double(wrapping[i]) + " of dimension " +
                              std::to_string(i) + " is not a multiple of resolution/tilings (" +
                              text::format_double(resolution[i] / tilings_) + ")",
                          path());
      }
      wrap_[static_cast<size_t>(i)] = static_cast<int64_t>(rounded);
    }
    quantized_.resize(static_cast<size_t>(n));
    residue_.resize(static_cast<size_t>(n));
    step_.resize(static_cast<size_t>(n));
    for (size_t i = 0; i < static_cast<size_t>(n); ++i) step_[i] = static_cast<int64_t>(1 + 2 * i) % tilings_;
    power_of_two_ = (memory_ & (memory_ - 1)) == 0;
    small_wrap_ = false;
    for (int64_t w : wrap_) small_wrap_ = small_wrap_ || (w != 0 && w < tilings_);
    fastmod_m_ = UINT64_MAX / static_cast<uint64_t>(memory_) + 1;
    configure_simd();
    prefix_h_.assign(lanes_, 0);
    work_h_.assign(lanes_, 0);
    claims_.clear();
    clear_cache();
    // The cache's buffers are sized here, so that filling an entry never allocates.
    for (CacheEntry& e : cache_) {
      e.input.resize(n);
      e.indices.reserve(static_cast<size_t>(tilings_));
    }
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") {
      claims_.clear();
      clear_cache();
    }
  }

  size_t memory() const override { return static_cast<size_t>(memory_); }
  // Without collision detection a projection is the hash of the input alone.
  bool pure() const override { return safe_ == 0; }

  void project(const Vector& in, Projection* out) const override { project(in, out, safe_ >= 1); }

  // Learners project the same inputs several times per step (a Q policy projects every action at
  // the next state, SARSA then projects the chosen one, and projects it again as the previous
  // pair one step later), so the last few projections are kept. Only without collision
  // detection (a pure function of the input), and only for the first thread that projects.

  void project(const Vector& in, const std::vector<Vector>& variants,
               std::vector<Projection>* out) const override {
    if (out->size() < variants.size()) out->resize(variants.size());
    const Eigen::Index n = in.size();
    // The variants share the leading input dimensions, and the hash mixes dimensions in order,
    // so without collision detection the hash state after those dimensions is computed once
    // per tiling and shared (the same arithmetic, so the same indices).
    const bool shared = safe_ == 0 && n > 0;
#if GRL_TILE_CODING_SIMD
    if (shared && simd_) {
      project_variants_simd(in, variants, out);
      return;
    }
#endif
    bool prefix_ready = false;
    for (size_t k = 0; k < variants.size(); ++k) {
      join(in, variants[k]);
      if (shared) {
        project(joined_, &(*out)[k], false, static_cast<size_t>(n), &prefix_ready, false);
      } else {
        project(joined_, &(*out)[k], safe_ == 2);
      }
    }
  }

 private:
  // All tilings in one pass without divisions: for tiling j the offset of dimension i is
  // j(1 + 2i), so the residue (q_i - j(1 + 2i)) mod T is updated incrementally. The kernel is
  // instantiated per input dimension so that its state stays in registers.
  // With prefix > 0 (no collision detection only), the hash state after the first `prefix`
  // dimensions comes from prefix_h_, computed on first use (*prefix_ready).
  // search = false skips the cache search (the result is still cached): variants of a new
  // input are almost never there.
  void project(const Vector& in, Projection* out, bool claim, size_t prefix = 0,
               bool* prefix_ready = nullptr, bool search = true) const {
    const size_t n = static_cast<size_t>(scale_.size());
    check_dimensions(static_cast<size_t>(in.size()));
    const bool cached = safe_ == 0 && owns_cache();
    uint64_t key = 0;
    if (cached) key = input_key(in);
    if (cached && search) {
      for (const CacheEntry& e : cache_) {
        if (e.key == key && e.valid && e.input.size() == in.size() && e.input == in) {
          out->set_index(e.indices.size());
          std::copy(e.indices.begin(), e.indices.end(), out->indices.begin());
          return;
        }
      }
    }
    if (prefix > 0 && prefix <= n && !claim && safe_ == 0) {
      compute_prefixed(in, out, prefix, prefix_ready);
    } else {
      compute(in, out, claim);
    }
    if (cached) remember(in, *out, key);
  }

  void check_dimensions(size_t dims) const {
    if (dims != static_cast<size_t>(scale_.size())) [[unlikely]] dimension_error(dims);
  }

  [[noreturn, gnu::noinline, gnu::cold]] void dimension_error(size_t dims) const {
    throw ConfigError("input has " + std::to_string(dims) + " dimensions but 'resolution' has " +
                          std::to_string(scale_.size()),
                      path());
  }

  // joined_ = [in ++ v] (n + v.size() elements; allocates only when that size changes).
  void join(const Vector& in, const Vector& v) const {
    const size_t n = static_cast<size_t>(in.size()), m = static_cast<size_t>(v.size());
    if (static_cast<size_t>(joined_.size()) != n + m) joined_.resize(static_cast<Eigen::Index>(n + m));
    double* joined = joined_.data();
    for (size_t i = 0; i < n; ++i) joined[i] = in.data()[i];
    for (size_t i = 0; i < m; ++i) joined[n + i] = v.data()[i];
  }

  // Caches the projection p of `in` (whose input_key is `key`), replacing the oldest entry.
  void remember(const Vector& in, const Projection& p, uint64_t key) const {
    CacheEntry& e = cache_[cache_next_];
    cache_next_ = (cache_next_ + 1) % cache_.size();
    for (Eigen::Index i = 0; i < in.size(); ++i) e.input.data()[i] = in.data()[i];  // sized in configure()
    e.indices.resize(p.indices.size());                          // reserved in configure()
    std::memcpy(e.indices.data(), p.indices.data(), p.indices.size() * sizeof(int64_t));
    e.key = key;
    e.valid = true;
  }

#if GRL_TILE_CODING_SIMD
  // The batch above on the vector kernel, without collision detection: the same arithmetic
  // (so the same indices and cache entries) with the per-call checks done once per batch and
  // the short copies inline.
  void project_variants_simd(const Vector& in, const std::vector<Vector>& variants,
                             std::vector<Projection>* out) const {
    const size_t n = static_cast<size_t>(in.size()), total = static_cast<size_t>(scale_.size());
    const size_t t = static_cast<size_t>(tilings_);
    const bool cached = owns_cache();
    bool prefix_ready = false;
    for (size_t k = 0; k < variants.size(); ++k) {
      check_dimensions(n + static_cast<size_t>(variants[k].size()));
      join(in, variants[k]);
      uint32_t* prefix = prefix_h_.data();
      uint32_t* work = work_h_.data();
      if (!prefix_ready) {
        std::fill(prefix, prefix + lanes_, 449u ^ static_cast<uint32_t>(total + 1));
        mix_simd(joined_, 0, n, prefix);
        prefix_ready = true;
      }
      std::memcpy(work, prefix, lanes_ * sizeof(uint32_t));
      mix_simd(joined_, n, total, work);
      Projection& p = (*out)[k];
      p.set_index(t);
      finish_simd(work, p.indices.data());
      if (cached) remember(joined_, p, input_key(joined_));
    }
  }
#endif

  static uint64_t input_key(const Vector& in) {
    uint64_t k = static_cast<uint64_t>(in.size());
    for (Eigen::Index i = 0; i < in.size(); ++i) {
      uint64_t bits;
      std::memcpy(&bits, in.data() + i, sizeof(bits));
      k = (k ^ bits) * 0x9E3779B97F4A7C15ULL;
    }
    return k;
  }

  bool owns_cache() const {
    const std::thread::id me = std::this_thread::get_id();
    std::thread::id owner = cache_owner_.load(std::memory_order_relaxed);
    if (owner == me) return true;
    if (owner == std::thread::id() &&
        cache_owner_.compare_exchange_strong(owner, me, std::memory_order_relaxed))
      return true;
    return false;
  }

  void clear_cache() const {
    for (CacheEntry& e : cache_) e.valid = false;
  }

  void compute(const Vector& in, Projection* out, bool claim) const {
    const size_t n = static_cast<size_t>(scale_.size());
    out->set_index(static_cast<size_t>(tilings_));
#if GRL_TILE_CODING_SIMD
    if (simd_ && !claim) {
      // Local buffers: projecting single inputs stays safe from several threads at once.
      alignas(32) uint32_t h[kMaxLanes];
      std::fill(h, h + lanes_, 449u ^ static_cast<uint32_t>(n + 1));
      mix_simd(in, 0, n, h);
      finish_simd(h, out->indices.data());
      return;
    }
#endif
    switch (n) {
      case 1: return kernel<1>(in, out->indices.data(), claim);
      case 2: return kernel<2>(in, out->indices.data(), claim);
      case 3: return kernel<3>(in, out->indices.data(), claim);
      case 4: return kernel<4>(in, out->indices.data(), claim);
      case 5: return kernel<5>(in, out->indices.data(), claim);
      case 6: return kernel<6>(in, out->indices.data(), claim);
      case 7: return kernel<7>(in, out->indices.data(), claim);
      case 8: return kernel<8>(in, out->indices.data(), claim);
      default: return kernel<0>(in, out->indices.data(), claim);
    }
  }

  // The kernel below in two passes: hash states of the shared leading dimensions per tiling
  // (once per set of variants), then the remaining dimensions and the tiling number.
  void compute_prefixed(const Vector& in, Projection* out, size_t prefix, bool* prefix_ready) const {
    const size_t n = static_cast<size_t>(scale_.size());
    const size_t t = static_cast<size_t>(tilings_);
    out->set_index(t);
    const uint32_t h0 = 449u ^ static_cast<uint32_t>(n + 1);
#if GRL_TILE_CODING_SIMD
    if (simd_) {
      if (!*prefix_ready) {
        std::fill(prefix_h_.begin(), prefix_h_.end(), h0);
        mix_simd(in, 0, prefix, prefix_h_.data());
        *prefix_ready = true;
      }
      std::copy(prefix_h_.begin(), prefix_h_.end(), work_h_.begin());
      mix_simd(in, prefix, n, work_h_.data());
      finish_simd(work_h_.data(), out->indices.data());
      return;
    }
#endif
    if (!*prefix_ready) {
      std::fill(prefix_h_.begin(), prefix_h_.end(), h0);
      mix_dims(in, 0, prefix, prefix_h_.data());
      *prefix_ready = true;
    }
    std::copy(prefix_h_.begin(), prefix_h_.end(), work_h_.begin());
    mix_dims(in, prefix, n, work_h_.data());
    constexpr uint32_t m = 0x5bd1e995;
    const uint64_t mask = static_cast<uint64_t>(memory_) - 1;
    int64_t* indices = out->indices.data();
    for (size_t j = 0; j < t; ++j) {
      uint32_t h = work_h_[j];
      uint32_t k = static_cast<uint32_t>(j);
      k *= m;
      k ^= k >> 24;
      k *= m;
      h *= m;
      h ^= k;
      h ^= h >> 13;
      h *= m;
      h ^= h >> 15;
      indices[j] = static_cast<int64_t>(power_of_two_ ? (h & mask) : reduce(h));
    }
  }

  // Mixes input dimensions [first, last) into the hash states h[j] of all tilings, exactly as
  // the kernel does for each tiling.
  void mix_dims(const Vector& in, size_t first, size_t last, uint32_t* h) const {
    constexpr uint32_t m = 0x5bd1e995;
    const int64_t t = tilings_;
    for (size_t i = first; i < last; ++i) {
      double d = std::floor(in[static_cast<Eigen::Index>(i)] * scale_[static_cast<Eigen::Index>(i)]);
      if (!(d >= -1e15)) d = -1e15;
      if (d > 1e15) d = 1e15;
      const int64_t q = static_cast<int64_t>(d);
      const int64_t w = wrap_[i], st = step_[i];
      int64_t r = positive_mod(q, t);
      const int64_t base = w != 0 ? positive_mod(q, w) : q;
      for (int64_t j = 0; j < t; ++j) {
        int64_t c = base - r;
        if (small_wrap_) [[unlikely]] {
          while (c < 0 && w != 0) c += w;
        } else {
          c += w & -static_cast<int64_t>(c < 0);
        }
        uint32_t k = static_cast<uint32_t>(static_cast<int32_t>(c));
        k *= m;
        k ^= k >> 24;
        k *= m;
        h[j] *= m;
        h[j] ^= k;
        const int64_t next = r - st;
        r = next + (t & -static_cast<int64_t>(next < 0));
      }
    }
  }

  // Eight tilings at a time in 32-bit vector lanes (AVX2, chosen at run time), for tile coding
  // without collision detection into a power-of-two memory. The hash only uses the low 32 bits
  // of each coordinate, and those follow from 32-bit arithmetic on the low bits of the
  // quantised input (c = base - r, plus W when base < r), so the indices are the same as the
  // scalar kernel's. The residues (q - j(1 + 2i)) mod T come from a table of j(1 + 2i) mod T.
  // GRL_NO_SIMD=1 in the environment turns the vector path off (tests compare the two).
  void configure_simd() {
    const size_t t = static_cast<size_t>(tilings_);
    lanes_ = (t + 7) / 8 * 8;
    simd_ = false;
#if GRL_TILE_CODING_SIMD
    const size_t n = static_cast<size_t>(scale_.size());
    const char* off = std::getenv("GRL_NO_SIMD");
    bool ok = __builtin_cpu_supports("avx2") && !(off != nullptr && off[0] != '\0' && off[0] != '0');
    ok = ok && safe_ == 0 && power_of_two_ && !small_wrap_;
    for (int64_t w : wrap_) ok = ok && w < (int64_t(1) << 31);
    simd_ = ok;
    offsets_.assign(n * lanes_, 0);
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < t; ++j)
        offsets_[i * lanes_ + j] = static_cast<uint32_t>((static_cast<int64_t>(j) * step_[i]) % tilings_);
    finals_.assign(lanes_, 0);
    constexpr uint32_t m = 0x5bd1e995;
    for (size_t j = 0; j < t; ++j) {
      uint32_t k = static_cast<uint32_t>(j);
      k *= m;
      k ^= k >> 24;
      k *= m;
      finals_[j] = k;
    }
    index_mask_ = static_cast<uint64_t>(memory_) - 1 >= 0xFFFFFFFFull ? 0xFFFFFFFFu
                                                                      : static_cast<uint32_t>(memory_ - 1);
#endif
  }

#if GRL_TILE_CODING_SIMD
  typedef uint32_t U8 __attribute__((vector_size(32)));
  typedef int32_t I8 __attribute__((vector_size(32)));

  // mix_dims for eight tilings per vector; h has lanes_ elements.
  __attribute__((target("avx2"))) void mix_simd(const Vector& in, size_t first, size_t last, uint32_t* h) const {
    constexpr uint32_t m = 0x5bd1e995;
    const int64_t t = tilings_;
    const U8 mv = {m, m, m, m, m, m, m, m};
    const I8 tv = I8{} + static_cast<int32_t>(t);
    for (size_t i = first; i < last; ++i) {
      double d = std::floor(in[static_cast<Eigen::Index>(i)] * scale_[static_cast<Eigen::Index>(i)]);
      if (!(d >= -1e15)) d = -1e15;
      if (d > 1e15) d = 1e15;
      const int64_t q = static_cast<int64_t>(d);
      const int64_t w = wrap_[i];
      const int64_t base = w != 0 ? positive_mod(q, w) : q;
      const I8 r0 = I8{} + static_cast<int32_t>(positive_mod(q, t));
      const U8 base_lo = U8{} + static_cast<uint32_t>(static_cast<uint64_t>(base));
      const I8 base_signed = I8{} + static_cast<int32_t>(w != 0 ? base : 0);  // base < W < 2^31
      const U8 wv = U8{} + static_cast<uint32_t>(w);
      const uint32_t* off = offsets_.data() + i * lanes_;
      for (size_t b = 0; b < lanes_; b += 8) {
        I8 o;
        std::memcpy(&o, off + b, sizeof(o));
        I8 r = r0 - o;
        r += (r < 0) & tv;
        U8 c = base_lo - (U8)r;
        if (w != 0) c += (U8)(base_signed < r) & wv;
        U8 k = c * mv;
        k ^= k >> 24;
        k *= mv;
        U8 hv;
        std::memcpy(&hv, h + b, sizeof(hv));
        hv *= mv;
        hv ^= k;
        std::memcpy(h + b, &hv, sizeof(hv));
      }
    }
  }

  // The tiling number, the final avalanche and the index, for all tilings.
  __attribute__((target("avx2"))) void finish_simd(const uint32_t* h, int64_t* indices) const {
    constexpr uint32_t m = 0x5bd1e995;
    const U8 mv = {m, m, m, m, m, m, m, m};
    const U8 mask = U8{} + index_mask_;
    alignas(32) uint32_t done[kMaxLanes];
    for (size_t b = 0; b < lanes_; b += 8) {
      U8 hv, k;
      std::memcpy(&hv, h + b, sizeof(hv));
      std::memcpy(&k, finals_.data() + b, sizeof(k));
      hv *= mv;
      hv ^= k;
      hv ^= hv >> 13;
      hv *= mv;
      hv ^= hv >> 15;
      hv &= mask;
      std::memcpy(done + b, &hv, sizeof(hv));
    }
    // Widened four at a time.
    const size_t t = static_cast<size_t>(tilings_);
    size_t j = 0;
    for (; j + 4 <= t; j += 4) {
      const __m256i y = _mm256_cvtepu32_epi64(_mm_load_si128(reinterpret_cast<const __m128i*>(done + j)));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(indices + j), y);
    }
    for (; j < t; ++j) indices[j] = static_cast<int64_t>(done[j]);
  }
#endif

  // N = 0: any dimension (uses the member buffers). Coordinates are hashed as they are formed.
  template <size_t N>
  void kernel(const Vector& in, int64_t* indices, bool claim) const {
    constexpr size_t kMax = N == 0 ? 1 : N;
    constexpr uint32_t m = 0x5bd1e995;
    const size_t n = N == 0 ? static_cast<size_t>(scale_.size()) : N;
    int64_t base_local[kMax], residue_local[kMax], wrap_local[kMax], step_local[kMax];
    int64_t* base = N == 0 ? quantized_.data() : base_local;
    int64_t* residue = N == 0 ? residue_.data() : residue_local;
    const int64_t* wrap = N == 0 ? wrap_.data() : wrap_local;
    const int64_t* step = N == 0 ? step_.data() : step_local;
    const int64_t t = tilings_;
    for (size_t i = 0; i < n; ++i) {
      if constexpr (N != 0) {
        wrap_local[i] = wrap_[i];
        step_local[i] = step_[i];
      }
      double d = std::floor(in[static_cast<Eigen::Index>(i)] * scale_[static_cast<Eigen::Index>(i)]);
      if (!(d >= -1e15)) d = -1e15;  // NaN and huge values stay defined
      if (d > 1e15) d = 1e15;
      const int64_t q = static_cast<int64_t>(d);
      residue[i] = positive_mod(q, t);
      // Coordinate c = q - residue, taken modulo the wrap when the dimension wraps; with
      // base = q mod W one conditional add of W restores the range (W >= T).
      base[i] = wrap[i] != 0 ? positive_mod(q, wrap[i]) : q;
    }
    const uint32_t h0 = 449u ^ static_cast<uint32_t>(n + 1);
    const bool small_wrap = small_wrap_, power_of_two = power_of_two_;
    const bool safe = safe_ > 0;
    const uint64_t mask = static_cast<uint64_t>(memory_) - 1;
    for (int64_t j = 0; j < t; ++j) {
      uint32_t h = h0;
#pragma GCC unroll 8
      for (size_t i = 0; i < n; ++i) {
        const int64_t r = residue[i];
        int64_t c = base[i] - r;
        if (small_wrap) [[unlikely]] {
          while (c < 0 && wrap[i] != 0) c += wrap[i];
        } else {
          c += wrap[i] & -static_cast<int64_t>(c < 0);
        }
        uint32_t k = static_cast<uint32_t>(static_cast<int32_t>(c));
        k *= m;
        k ^= k >> 24;
        k *= m;
        h *= m;
        h ^= k;
        const int64_t next = r - step[i];
        residue[i] = next + (t & -static_cast<int64_t>(next < 0));
      }
      uint32_t k = static_cast<uint32_t>(j);
      k *= m;
      k ^= k >> 24;
      k *= m;
      h *= m;
      h ^= k;
      h ^= h >> 13;
      h *= m;
      h ^= h >> 15;
      int64_t index = static_cast<int64_t>(power_of_two ? (h & mask) : reduce(h));
      if (safe) [[unlikely]] index = probe(h, index, claim);
      indices[j] = index;
    }
  }

  // h mod memory, exactly, with a multiplication instead of a division (Lemire's fastmod).
  uint64_t reduce(uint32_t h) const {
    if (power_of_two_) return h & (static_cast<uint64_t>(memory_) - 1);
    const uint64_t low = fastmod_m_ * h;
    return static_cast<uint64_t>((static_cast<unsigned __int128>(low) * static_cast<uint64_t>(memory_)) >> 64);
  }

  static int64_t positive_mod(int64_t a, int64_t m) {
    int64_t r = a % m;
    return r < 0 ? r + m : r;
  }

  // Collision detection: linear probing in a table of claimed hashes.
  int64_t probe(uint32_t h, int64_t index, bool claim) const {
    const int64_t stored = static_cast<int64_t>(h) + 1;  // 0 is "empty"
    for (int64_t k = 0; k < memory_; ++k) {
      const int64_t* e = claims_.find(index);
      if (e == nullptr) {
        if (claim) claims_.insert(index, stored);
        return index;
      }
      if (*e == stored) return index;
      index = index + 1 == memory_ ? 0 : index + 1;
    }
    return static_cast<int64_t>(reduce(h));  // table full
  }

  int tilings_ = 16, safe_ = 0;
  int64_t memory_ = 8388608;
  Vector scale_;
  std::vector<int64_t> wrap_;
  std::vector<int64_t> step_;
  bool power_of_two_ = false, small_wrap_ = false;
  uint64_t fastmod_m_ = 1;
  mutable std::vector<int64_t> quantized_, residue_;
  mutable Vector joined_;
  mutable std::vector<uint32_t> prefix_h_, work_h_;
  // Vector path (configure_simd): tilings rounded up to whole vectors, per-dimension offset
  // tables, the mixed tiling numbers, the index mask.
  bool simd_ = false;
  size_t lanes_ = 16;
  std::vector<uint32_t> offsets_, finals_;
#if GRL_TILE_CODING_SIMD
  uint32_t index_mask_ = 0;
  static constexpr size_t kMaxLanes = 4096;  // the largest number of tilings (a multiple of 8)
#endif
  mutable SparseMap<int64_t> claims_;
  struct CacheEntry {
    Vector input;
    std::vector<int64_t> indices;
    uint64_t key = 0;
    bool valid = false;
  };
  mutable std::array<CacheEntry, 8> cache_;
  mutable size_t cache_next_ = 0;
  mutable std::atomic<std::thread::id> cache_owner_{};
};

GRL_REGISTER_TYPE(TileCodingProjector, "projector/tile_coding", "Hashed tile coding projector",
                  "projector/tilecoding");

}  // namespace
}  // namespace grl
