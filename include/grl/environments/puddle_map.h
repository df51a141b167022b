// mapping/puddle: a procedurally generated 65x65 height map on the unit square, shared by the
// mountain world and the puddle world (environment facts, section 5).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "grl/policies/policy.h"

namespace grl {

// The drand48 family's 48-bit linear congruential generator, written out so that maps generated
// from a seed are the same on every platform (and equal the reference's).
class Lcg48 {
 public:
  Lcg48() = default;  // the unseeded drand48 state
  explicit Lcg48(int64_t seed) { seed_with(seed); }
  // srand48 semantics: the high 32 bits of the state are the low 32 bits of the seed.
  void seed_with(int64_t seed) {
    state_ = ((static_cast<uint64_t>(seed) & 0xffffffffULL) << 16) | 0x330eULL;
  }
  // drand48: uniform in [0, 1) with 48 random bits.
  double uniform() {
    state_ = (0x5deece66dULL * state_ + 0xbULL) & ((1ULL << 48) - 1);
    return static_cast<double>(state_) * 0x1.0p-48;
  }
  uint64_t state() const { return state_; }

 private:
  uint64_t state_ = 0x1234abcd330eULL;
};

class PuddleMap : public Mapping {
 public:
  static constexpr int kSize = 65;

  static void request(const std::string& role, ConfigurationRequest* config);
  void configure(Configuration& config) override;
  // Input (x, y); result [height].
  double read(const Vector& input, Vector* result) override;

  // Bilinearly interpolated height in [0, 1] at (x, y); cells clamp at the borders.
  double height(double x, double y) const {
    const double lx = x * (kSize - 1), ly = y * (kSize - 1);
    int ix = static_cast<int>(std::floor(lx)), iy = static_cast<int>(std::floor(ly));
    ix = ix < 0 ? 0 : (ix > kSize - 2 ? kSize - 2 : ix);
    iy = iy < 0 ? 0 : (iy > kSize - 2 ? kSize - 2 : iy);
    double fx = lx - ix, fy = ly - iy;
    fx = fx < 0 ? 0 : (fx > 1 ? 1 : fx);
    fy = fy < 0 ? 0 : (fy > 1 ? 1 : fy);
    const double* row0 = &map_[static_cast<size_t>(iy) * kSize];
    const double* row1 = row0 + kSize;
    return (1 - fy) * ((1 - fx) * row0[ix] + fx * row0[ix + 1]) +
           fy * ((1 - fx) * row1[ix] + fx * row1[ix + 1]);
  }
  // Grid value at row `iy` (y index), column `ix` (x index).
  double cell(int iy, int ix) const { return map_[static_cast<size_t>(iy) * kSize + ix]; }

 private:
  std::vector<double> map_;
};

}  // namespace grl
