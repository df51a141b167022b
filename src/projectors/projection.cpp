#include "grl/projectors/projection.h"

#include "grl/projectors/projector.h"

namespace grl {

double Projection::squared_norm() const {
  if (kind == Kind::kDense) return dense.squaredNorm();
  double s = 0;
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] == kInvalid) continue;
    s += weights.empty() ? 1.0 : weights[i] * weights[i];
  }
  return s;
}

bool Projection::operator==(const Projection& o) const {
  if (kind != o.kind) return false;
  if (kind == Kind::kDense) return dense == o.dense;
  return indices == o.indices && weights == o.weights;
}

void Projector::project(const Vector& in, const std::vector<Vector>& variants,
                        std::vector<Projection>* out) const {
  if (out->size() < variants.size()) out->resize(variants.size());
  thread_local Vector joined;
  for (size_t k = 0; k < variants.size(); ++k) {
    const Vector& v = variants[k];
    if (joined.size() != in.size() + v.size()) joined.resize(in.size() + v.size());
    joined.head(in.size()) = in;
    joined.tail(v.size()) = v;
    project(joined, &(*out)[k]);
  }
}

}  // namespace grl
