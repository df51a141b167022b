// Cooperative interruption: grld's SIGINT/SIGTERM handler requests a stop; experiments poll it at
// step boundaries and finish cleanly, so output files are complete.
#pragma once

#include <atomic>

namespace grl {

std::atomic<bool>& stop_flag();
inline bool stop_requested() { return stop_flag().load(std::memory_order_relaxed); }
inline void request_stop() { stop_flag().store(true, std::memory_order_relaxed); }

}  // namespace grl
