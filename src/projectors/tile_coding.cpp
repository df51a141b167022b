// projector/tile_coding (algorithm facts B.1): hashed tile coding after Sutton's tiles, with
// asymmetric offsets and a MurmurHash2-style hash of the integer tile coordinates.
#include <climits>
#include <cmath>

#include "grl/core/sparse_map.h"
#include "grl/core/text.h"
#include "grl/projectors/projector.h"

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
    coords_.resize(static_cast<size_t>(n) + 1);
    claims_.clear();
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") claims_.clear();
  }

  size_t memory() const override { return static_cast<size_t>(memory_); }

  void project(const Vector& in, Projection* out) const override { project(in, out, safe_ >= 1); }

  void project(const Vector& in, const std::vector<Vector>& variants,
               std::vector<Projection>* out) const override {
    if (out->size() < variants.size()) out->resize(variants.size());
    const Eigen::Index n = in.size();
    for (size_t k = 0; k < variants.size(); ++k) {
      const Vector& v = variants[k];
      if (joined_.size() != n + v.size()) joined_.resize(n + v.size());
      joined_.head(n) = in;
      joined_.tail(v.size()) = v;
      project(joined_, &(*out)[k], safe_ == 2);
    }
  }

 private:
  void project(const Vector& in, Projection* out, bool claim) const {
    const size_t n = quantized_.size();
    if (static_cast<size_t>(in.size()) != n) {
      throw ConfigError("input has " + std::to_string(in.size()) + " dimensions but 'resolution' has " +
                            std::to_string(n),
                        path());
    }
    for (size_t i = 0; i < n; ++i) {
      double q = std::floor(in[static_cast<Eigen::Index>(i)] * scale_[static_cast<Eigen::Index>(i)]);
      if (!(q >= -1e15)) q = q > 0 ? 1e15 : -1e15;  // NaN and huge values stay defined
      if (q > 1e15) q = 1e15;
      quantized_[i] = static_cast<int64_t>(q);
    }
    out->set_index(static_cast<size_t>(tilings_));
    const int64_t t = tilings_;
    for (int64_t j = 0; j < t; ++j) {
      for (size_t i = 0; i < n; ++i) {
        const int64_t b = j * static_cast<int64_t>(1 + 2 * i);
        const int64_t q = quantized_[i];
        int64_t c = q - positive_mod(q - b, t);
        if (wrap_[i] != 0) c = positive_mod(c, wrap_[i]);
        coords_[i] = static_cast<uint32_t>(static_cast<int32_t>(c));
      }
      coords_[n] = static_cast<uint32_t>(j);
      const uint32_t h = hash(coords_.data(), n + 1);
      int64_t index = static_cast<int64_t>(h % static_cast<uint64_t>(memory_));
      if (safe_ > 0) index = probe(h, index, claim);
      out->indices[static_cast<size_t>(j)] = index;
    }
  }

  static int64_t positive_mod(int64_t a, int64_t m) {
    int64_t r = a % m;
    return r < 0 ? r + m : r;
  }

  static uint32_t hash(const uint32_t* k, size_t n) {
    const uint32_t m = 0x5bd1e995;
    uint32_t h = 449u ^ static_cast<uint32_t>(n);
    for (size_t i = 0; i < n; ++i) {
      uint32_t x = k[i];
      x *= m;
      x ^= x >> 24;
      x *= m;
      h *= m;
      h ^= x;
    }
    h ^= h >> 13;
    h *= m;
    h ^= h >> 15;
    return h;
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
    return static_cast<int64_t>(h % static_cast<uint64_t>(memory_));  // table full
  }

  int tilings_ = 16, safe_ = 0;
  int64_t memory_ = 8388608;
  Vector scale_;
  std::vector<int64_t> wrap_;
  mutable std::vector<int64_t> quantized_;
  mutable std::vector<uint32_t> coords_;
  mutable Vector joined_;
  mutable SparseMap<int64_t> claims_;
};

GRL_REGISTER_TYPE(TileCodingProjector, "projector/tile_coding", "Hashed tile coding projector",
                  "projector/tilecoding");

}  // namespace
}  // namespace grl
