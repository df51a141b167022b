// Sample projectors (projector/sample/*) keep a store of (input, output) samples and project an
// input onto some of them: the indices of a projection are sample indices, the weights say how
// much each sample counts (they sum to 1), and `query` holds the projected input. Sample-based
// representations (representation/llr) read the stored outputs and add samples on write.
#pragma once

#include "grl/projectors/projector.h"

namespace grl {

class SampleProjector : public Projector {
 public:
  // Input and output dimensions of the stored samples.
  virtual size_t inputs() const = 0;
  virtual size_t outputs() const = 0;
  // Number of stored samples; indices of projections are below this.
  virtual size_t samples() const = 0;
  virtual const Vector& sample_input(size_t i) const = 0;
  virtual const Vector& sample_output(size_t i) const = 0;
  // Writable stored output (representation updates move the outputs of the neighbours).
  virtual Vector& sample_output(size_t i) = 0;
  // Stores a sample. Once the store is full the oldest sample is replaced.
  virtual void push(const Vector& input, const Vector& output) = 0;
  // End of a batch of pushes: rebuild search structures (k-d tree, forest).
  virtual void finalize() {}
};

}  // namespace grl
