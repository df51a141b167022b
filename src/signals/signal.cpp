#include "grl/signals/signal.h"

namespace grl {

GRL_REGISTER_TYPE(VectorSignal, "signal/vector", "Vector-based signal (state, observation, etc.)", "state");
GRL_REGISTER_TYPE(MatrixSignal, "signal/matrix", "Matrix-based signal (trajectory, etc.)", "trajectory");

}  // namespace grl
