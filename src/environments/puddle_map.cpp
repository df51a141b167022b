// mapping/puddle (environment facts, section 5): Gaussian-filtered noise squashed into [0, 1].
#include "grl/environments/puddle_map.h"

#include <algorithm>
#include <cmath>

#include "grl/core/component.h"

namespace grl {

void PuddleMap::request(const std::string& role, ConfigurationRequest* config) {
  config->push_back(CRP::Int("seed", "World seed (0 = the generator's unseeded state)", 1));
  config->push_back(CRP::Double("smoothing", "Standard deviation of Gaussian filter", 0.1).min(0));
  config->push_back(CRP::Double("steepness", "Parameter of sigmoid stretching", 1).range(1, 50));
}

namespace {
void normalize(std::vector<double>* m, double lo, double hi) {
  const auto [mn, mx] = std::minmax_element(m->begin(), m->end());
  const double a = *mn, b = *mx;
  const double span = b > a ? b - a : 1;
  for (double& v : *m) v = lo + (hi - lo) * (v - a) / span;
}
}  // namespace

void PuddleMap::configure(Configuration& config) {
  const int64_t seed = config.get<int64_t>("seed");
  const double sigma = config.get<double>("smoothing");
  const double steepness = config.get<double>("steepness");

  Lcg48 rng;
  if (seed != 0) rng.seed_with(seed);

  int fsz = static_cast<int>(std::floor(kSize * 2 * 2.96 * sigma));
  fsz += fsz % 2;  // the reference's "make odd" makes it even; kept for identical maps
  const int n = fsz > 0 ? kSize + fsz - 1 : kSize;
  std::vector<double> noise(static_cast<size_t>(n) * n);
  for (double& v : noise) {
    const double u1 = rng.uniform(), u2 = rng.uniform();
    // u1 == 0 (probability 2^-48) would give an infinite sample; treat it as the smallest step.
    v = std::sqrt(-2 * std::log(u1 > 0 ? u1 : 0x1.0p-48)) * std::cos(2 * M_PI * u2);
  }

  map_.assign(static_cast<size_t>(kSize) * kSize, 0);
  if (fsz > 0) {
    std::vector<double> kernel(static_cast<size_t>(fsz) * fsz);
    const double center = (fsz - 1) / 2.0;
    for (int i = 0; i < fsz; ++i) {
      for (int j = 0; j < fsz; ++j) {
        const double x = (i - center) / kSize, y = (j - center) / kSize;
        kernel[static_cast<size_t>(i) * fsz + j] = std::exp(-(x * x + y * y) / (2 * sigma * sigma));
      }
    }
    const double count = static_cast<double>(fsz) * fsz;
    for (int i = 0; i < kSize; ++i) {
      for (int j = 0; j < kSize; ++j) {
        double sum = 0;
        for (int a = 0; a < fsz; ++a) {
          const double* nrow = &noise[static_cast<size_t>(i + a) * n + j];
          const double* krow = &kernel[static_cast<size_t>(a) * fsz];
          for (int b = 0; b < fsz; ++b) sum += nrow[b] * krow[b];
        }
        map_[static_cast<size_t>(i) * kSize + j] = sum / count;
      }
    }
  } else {
    map_ = noise;
  }

  normalize(&map_, -1, 1);
  for (double& v : map_) v = 1 / (1 + std::exp(-steepness * v));
  normalize(&map_, 0, 1);
}

double PuddleMap::read(const Vector& input, Vector* result) {
  if (input.size() < 2) throw NumericError(path(), "expected an (x, y) input");
  const double h = height(input[0], input[1]);
  result->resize(1);
  (*result)[0] = h;
  return h;
}

GRL_REGISTER_TYPE(PuddleMap, "mapping/puddle", "Random 2D puddles");

}  // namespace grl
