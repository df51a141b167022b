#include "grl/core/text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <ostream>

namespace grl::text {

std::string format_double(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0) return "0";  // also folds -0
  char buf[64];
  auto result = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, result.ptr);
}

std::string format_vector(const Vector& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) s += ", ";
    s += format_double(v[i]);
  }
  return s + "]";
}

std::string format_fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  return buf;
}

namespace {

// Writes buf[0, len) right-aligned in `width` columns, with one stream call when the padded text
// fits in buf (cap bytes).
void put_padded(std::ostream& os, char* buf, size_t cap, size_t len, int width) {
  const size_t w = width > 0 ? static_cast<size_t>(width) : 0;
  if (len >= w) {
    os.write(buf, static_cast<std::streamsize>(len));
    return;
  }
  if (w <= cap) {
    std::memmove(buf + (w - len), buf, len);
    std::memset(buf, ' ', w - len);
    os.write(buf, static_cast<std::streamsize>(w));
    return;
  }
  for (size_t pad = w - len; pad > 0;) {
    static constexpr char kSpaces[] = "                                ";
    const size_t n = std::min<size_t>(pad, 32);
    os.write(kSpaces, static_cast<std::streamsize>(n));
    pad -= n;
  }
  os.write(buf, static_cast<std::streamsize>(len));
}

// Fixed-point with at most 3 decimals through integers: v * 10^d needs at most 53 + 10 bits, so
// in a long double with a 64-bit significand the product is exact, and rounding it to an
// integer in the default mode (to nearest, ties to even) rounds the exact binary value as
// printf does. Returns 0 when it does not apply (no such long double, or |v| too large).
size_t fixed_by_integers(double v, int decimals, char* buf) {
  if constexpr (std::numeric_limits<long double>::digits < 64) {
    return 0;
  } else {
    static constexpr long double kScale[] = {1, 10, 100, 1000};
    if (decimals < 0 || decimals > 3 || !(std::fabs(v) < 1e15)) return 0;
    const long double x = static_cast<long double>(std::fabs(v)) * kScale[decimals];
    uint64_t n = static_cast<uint64_t>(std::llrint(x));
    char digits[24];
    size_t k = 0;
    do {
      digits[k++] = static_cast<char>('0' + n % 10);
      n /= 10;
    } while (n != 0 || k <= static_cast<size_t>(decimals));
    size_t len = 0;
    if (std::signbit(v)) buf[len++] = '-';
    while (k > static_cast<size_t>(decimals)) buf[len++] = digits[--k];
    if (decimals > 0) {
      buf[len++] = '.';
      while (k > 0) buf[len++] = digits[--k];
    }
    return len;
  }
}

}  // namespace

void put_fixed(std::ostream& os, double value, int decimals, int width) {
  char buf[400];  // the widest fixed-point double (1.8e308 with its decimals) fits
  size_t len = 0;
  if (!std::isfinite(value)) {  // as printf writes them: "inf", "-inf", "nan", "-nan"
    const char* s = std::isnan(value) ? (std::signbit(value) ? "-nan" : "nan") : (value < 0 ? "-inf" : "inf");
    len = std::strlen(s);
    std::memcpy(buf, s, len);
  } else if ((len = fixed_by_integers(value, decimals, buf)) == 0) {
    len = static_cast<size_t>(
        std::to_chars(buf, buf + sizeof(buf), value, std::chars_format::fixed, std::min(decimals, 60)).ptr - buf);
  }
  put_padded(os, buf, sizeof(buf), len, width);
}

void put_int(std::ostream& os, int64_t value, int width) {
  char buf[64];
  const size_t len = static_cast<size_t>(std::to_chars(buf, buf + sizeof(buf), value).ptr - buf);
  put_padded(os, buf, sizeof(buf), len, width);
}

size_t edit_distance(std::string_view a, std::string_view b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<size_t>> d(n + 1, std::vector<size_t>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string closest(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_distance = std::string::npos;
  for (const std::string& c : candidates) {
    const size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  // Plausible typo: at most a third of the word wrong (at least 2 edits allowed), or the word is a
  // substring of the candidate (an abbreviation) or vice versa.
  const size_t limit = std::max<size_t>(2, word.size() / 3);
  if (best_distance <= limit) return best;
  for (const std::string& c : candidates) {
    if (word.size() >= 3 && c.find(word) != std::string::npos) return c;
  }
  return "";
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string c = closest(word, candidates);
  return c.empty() ? "" : "did you mean '" + c + "'?";
}

std::vector<std::string> split(std::string_view s, char separator) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    size_t pos = s.find(separator, start);
    out.emplace_back(s.substr(start, pos == std::string_view::npos ? pos : pos - start));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return out;
}

std::string trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) out += separator;
    out += items[i];
  }
  return out;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

bool parse_double(std::string_view s, double* out) {
  if (s.empty()) return false;
  if (s == "inf" || s == "+inf" || s == ".inf" || s == "+.inf") {
    *out = kInf;
    return true;
  }
  if (s == "-inf" || s == "-.inf") {
    *out = -kInf;
    return true;
  }
  const char* begin = s.data();
  const char* end = begin + s.size();
  if (*begin == '+') ++begin;
  auto result = std::from_chars(begin, end, *out);
  if (result.ec != std::errc() || result.ptr != end) return false;
  return !std::isnan(*out);
}

}  // namespace grl::text
