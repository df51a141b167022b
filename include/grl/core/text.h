// Small text helpers shared by the configuration system and the executables.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "grl/core/types.h"

namespace grl::text {

// Shortest decimal representation that reads back to the same double.
std::string format_double(double value);
// "[1, 2.5, 3]"
std::string format_vector(const Vector& v);
// Fixed-point with `decimals` digits.
std::string format_fixed(double value, int decimals);
// Output columns, exactly as `os << std::setw(width) << std::fixed << std::setprecision(decimals)
// << value` (and `<< std::setw(width) << value` for integers) would write them, but through
// std::to_chars: an output row costs a tenth of the stream formatting, and the stream's own
// format flags are neither used nor changed.
void put_fixed(std::ostream& os, double value, int decimals, int width);
void put_int(std::ostream& os, int64_t value, int width);

// Optimal string alignment distance (Levenshtein plus adjacent transpositions).
size_t edit_distance(std::string_view a, std::string_view b);
// The closest candidate if it is close enough to be a plausible typo, else "".
std::string closest(std::string_view word, const std::vector<std::string>& candidates);
// " (did you mean 'x'?)" or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

std::vector<std::string> split(std::string_view s, char separator);
std::string trim(std::string_view s);
std::string join(const std::vector<std::string>& items, std::string_view separator);
bool starts_with(std::string_view s, std::string_view prefix);
bool ends_with(std::string_view s, std::string_view suffix);

// Parses a complete floating point number ("1e-3", "inf", "-inf"); false on anything else.
bool parse_double(std::string_view s, double* out);

}  // namespace grl::text
