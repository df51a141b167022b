// projector/identity: the input itself as a dense feature vector (for representations that take
// raw inputs, such as representation/parameterized/ann, usually behind projector/pre/normalizing).
#include "grl/projectors/projector.h"

namespace grl {
namespace {

class IdentityProjector : public Projector {
 public:
  void project(const Vector& in, Projection* out) const override {
    out->set_dense(in.size());
    out->dense = in;
  }
  // The feature count is the input size, which the projector does not know in advance.
  size_t memory() const override { return 0; }
};

GRL_REGISTER_TYPE(IdentityProjector, "projector/identity", "Simply returns the input vector");

}  // namespace
}  // namespace grl
