// Arithmetic on numbers and vectors in configuration values (config facts 1.6).
//
//   + - *   element-wise, scalars broadcast     ++  concatenation      --  integer range [a, b)
//   **      replication (v ** n)                ( ) grouping           [a, b, c] vectors
// Precedence, lowest first: ++, --, + -, *, **, unary minus. `*` binds tighter than `+`
// (a deliberate difference from the reference, which is strictly left to right).
// Identifiers (anything that is not a number or operator, e.g. experiment/task/observation_dims
// or ../action_min) are looked up through a resolver.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "grl/core/types.h"

namespace grl {

// A numeric value: a scalar or a vector.
struct Numeric {
  Vector v;
  bool scalar = true;

  static Numeric of(double d) { return {Vector::Constant(1, d), true}; }
  static Numeric of(const Vector& x) { return {x, false}; }
};

struct ExpressionResult {
  enum class Status { kNumeric, kNotNumeric };
  Status status = Status::kNotNumeric;
  Numeric value;
  std::string reason;  // why it is not numeric: the offending token
  std::vector<std::string> warnings;
  bool numeric() const { return status == Status::kNumeric; }
};

// Resolves an identifier to a number or vector. Returns nullopt if the identifier is not a
// known name; throws ConfigError for identifiers that name something unusable.
using Resolver = std::function<std::optional<Numeric>(const std::string& identifier)>;

// Evaluates `text`. Errors in numeric expressions (size mismatch, bad range) throw ConfigError
// without a path; callers add it.
ExpressionResult evaluate_expression(std::string_view text, const Resolver& resolve);

// True if `c` separates tokens in expressions (so it cannot appear in a referenced name).
bool is_expression_separator(char c);

}  // namespace grl
