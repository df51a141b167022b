// A Projection is a feature vector: sparse (indices with optional weights: tile coding, grids,
// RBFs) or dense (Fourier, identity, ANN inputs). Buffers keep their capacity between calls, so
// projecting into an existing Projection does not allocate.
#pragma once

#include <cstdint>
#include <vector>

#include "grl/core/types.h"

namespace grl {

struct Projection {
  enum class Kind { kIndex, kDense };
  static constexpr int64_t kInvalid = -1;  // an index removed (e.g. by a replacing trace)

  Kind kind = Kind::kIndex;
  std::vector<int64_t> indices;  // kIndex
  std::vector<double> weights;   // kIndex: empty means binary features
  Vector dense;                  // kDense
  // The projected input, kept by sample projectors (projector/sample/*): their indices refer to
  // stored samples, and sample-based representations (representation/llr) store new samples at
  // the query point. Empty for every other projector.
  Vector query;

  bool binary() const { return kind == Kind::kIndex && weights.empty(); }

  void set_index(size_t n) {
    kind = Kind::kIndex;
    indices.resize(n);
    weights.clear();
  }
  void set_weighted(size_t n) {
    kind = Kind::kIndex;
    indices.resize(n);
    weights.resize(n);
  }
  void set_dense(Eigen::Index n) {
    kind = Kind::kDense;
    indices.clear();
    weights.clear();
    if (dense.size() != n) dense.resize(n);
  }
  // Copies without allocating when capacities suffice.
  void assign(const Projection& o) {
    kind = o.kind;
    indices = o.indices;
    weights = o.weights;
    if (o.kind == Kind::kDense) dense = o.dense;
  }
  // Sum of squared feature activations (number of valid indices for binary features).
  double squared_norm() const;
  bool operator==(const Projection& o) const;
};

}  // namespace grl
