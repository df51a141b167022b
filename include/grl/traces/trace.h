// Eligibility traces: a queue of projections, each with the product of the decays added after
// it (algorithm facts B.3).
#pragma once

#include <vector>

#include "grl/core/configurable.h"
#include "grl/projectors/projection.h"

namespace grl {

struct TraceEntry {
  Projection projection;
  double weight = 1.0;  // product of the decays of newer entries
  double decay = 1.0;   // decay this entry was added with
  // Index projections: the number of valid indices (not Projection::kInvalid), kept by the
  // trace. A trace only ever removes indices from an entry, and lowers `valid` when it does, so
  // a representation can skip an entry that has none left (dense projections count 1).
  size_t valid = 0;

  // Where a representation keeps the parameters of the projection's indices (one position per
  // index), filled and checked by the representation that updates through the trace; `owner`
  // and `epoch` say whose positions they are. Traces call forget_cells() whenever they store a
  // new projection in the entry, and removed(j) whenever they remove index j from it (set it to
  // kInvalid): its position then points at one of the representation's sinks (cells_sink +
  // cells_sink_step * (j % kSinks), positions no parameter has), so that an update adds to every
  // position without a branch per index, and the positions never need to be gathered again.
  static constexpr size_t kSinks = 16;
  mutable std::vector<uint32_t> cells;
  mutable uint32_t cells_sink = 0, cells_sink_step = 1;
  mutable const void* cells_owner = nullptr;
  mutable uint64_t cells_epoch = 0;

  void removed(size_t j) const {
    if (j < cells.size()) cells[j] = cells_sink + cells_sink_step * static_cast<uint32_t>(j % kSinks);
  }
  void forget_cells() { cells_owner = nullptr; }
};

class Trace : public Configurable {
 public:
  // Adds `p`; every existing entry's weight is multiplied by `decay`.
  virtual void add(const Projection& p, double decay) = 0;
  virtual void clear() = 0;
  virtual size_t size() const = 0;
  // Entries in any order (0 <= i < size()).
  virtual const TraceEntry& entry(size_t i) const = 0;

  // All size() entries as at most two contiguous runs (a ring buffer's two halves), in the
  // order of entry(i): a representation walks them without a call per entry.
  struct Runs {
    const TraceEntry* first = nullptr;
    size_t first_size = 0;
    const TraceEntry* second = nullptr;
    size_t second_size = 0;
  };
  virtual Runs runs() const = 0;
};

}  // namespace grl
