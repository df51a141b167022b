// Helpers shared by the projectors of this folder.
#pragma once

#include <string>
#include <vector>

#include "grl/core/configurable.h"
#include "grl/core/text.h"
#include "grl/projectors/projector.h"

namespace grl::projector_util {

// The provided-value type of an input limit for a projector requested with `role`: observation
// ranges by default, action ranges for ".action", both concatenated for ".pair" (Q functions
// project [observation, action]).
inline std::string limit_type(const std::string& role, const std::string& which) {
  if (text::starts_with(role, "pair"))
    return "vector.observation_" + which + "+vector.action_" + which;
  if (text::starts_with(role, "action")) return "vector.action_" + which;
  return "vector.observation_" + which;
}

// The type of a downstream projector: same role as this one.
inline std::string downstream_type(const std::string& role) {
  return role.empty() ? "projector" : "projector." + role;
}

// Reads input_min/input_max (equal, non-zero size, min < max) from `config`.
inline void read_limits(const Configuration& config, const std::string& path, Vector* min,
                        Vector* max) {
  *min = config.get<Vector>("input_min");
  *max = config.get<Vector>("input_max");
  if (min->size() == 0) throw ConfigError("'input_min' is empty; give the lower input limits", path);
  if (max->size() != min->size()) {
    throw ConfigError("'input_max' has " + std::to_string(max->size()) + " elements but 'input_min' has " +
                          std::to_string(min->size()),
                      path);
  }
  for (Eigen::Index i = 0; i < min->size(); ++i) {
    if (!((*max)[i] > (*min)[i])) {
      throw ConfigError("'input_max' must exceed 'input_min' in every dimension, found input_min " +
                            text::format_vector(*min) + " and input_max " + text::format_vector(*max),
                        path);
    }
  }
}

inline void check_size(const Vector& in, Eigen::Index expected, const std::string& path) {
  if (in.size() != expected) {
    throw ConfigError("input has " + std::to_string(in.size()) + " dimensions, expected " +
                          std::to_string(expected),
                      path);
  }
}

// [in ++ variant] into a reused buffer.
inline const Vector& join(const Vector& in, const Vector& variant, Vector* buffer) {
  if (buffer->size() != in.size() + variant.size()) buffer->resize(in.size() + variant.size());
  buffer->head(in.size()) = in;
  buffer->tail(variant.size()) = variant;
  return *buffer;
}

// Grows `out` to hold n projections (never shrinks, so buffers keep their capacity).
inline void reserve(std::vector<Projection>* out, size_t n) {
  if (out->size() < n) out->resize(n);
}

}  // namespace grl::projector_util
