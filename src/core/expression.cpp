#include "expression.h"

#include <cctype>
#include <cmath>
#include <vector>

#include "grl/core/errors.h"
#include "grl/core/text.h"

namespace grl {

bool is_expression_separator(char c) {
  return c == ' ' || c == '\t' || c == '[' || c == ']' || c == '+' || c == ',' || c == '-' ||
         c == '*' || c == '(' || c == ')';
}

namespace {

enum class Tok { kNumber, kIdent, kPlus, kMinus, kTimes, kConcat, kRange, kRepeat, kComma,
                 kLParen, kRParen, kLBracket, kRBracket, kEnd };

struct Token {
  Tok kind;
  std::string text;
  double number = 0;
};

// Thrown internally when the text is not an arithmetic expression at all.
struct NotNumeric {
  std::string reason;
};

std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t') {
      ++i;
      continue;
    }
    auto two = [&](char a, char b) { return c == a && i + 1 < s.size() && s[i + 1] == b; };
    if (two('+', '+')) { out.push_back({Tok::kConcat, "++"}); i += 2; continue; }
    if (two('-', '-')) { out.push_back({Tok::kRange, "--"}); i += 2; continue; }
    if (two('*', '*')) { out.push_back({Tok::kRepeat, "**"}); i += 2; continue; }
    switch (c) {
      case '+': out.push_back({Tok::kPlus, "+"}); ++i; continue;
      case '-': out.push_back({Tok::kMinus, "-"}); ++i; continue;
      case '*': out.push_back({Tok::kTimes, "*"}); ++i; continue;
      case ',': out.push_back({Tok::kComma, ","}); ++i; continue;
      case '(': out.push_back({Tok::kLParen, "("}); ++i; continue;
      case ')': out.push_back({Tok::kRParen, ")"}); ++i; continue;
      case '[': out.push_back({Tok::kLBracket, "["}); ++i; continue;
      case ']': out.push_back({Tok::kRBracket, "]"}); ++i; continue;
      default: break;
    }
    // A word: up to the next separator. An exponent sign inside a number ("1e-3") belongs to it.
    size_t j = i;
    while (j < s.size()) {
      if (is_expression_separator(s[j])) {
        const bool exponent_sign = (s[j] == '-' || s[j] == '+') && j > i &&
                                   (s[j - 1] == 'e' || s[j - 1] == 'E') &&
                                   j + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[j + 1])) &&
                                   (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.');
        if (!exponent_sign) break;
      }
      ++j;
    }
    std::string word(s.substr(i, j - i));
    double d;
    if (text::parse_double(word, &d)) {
      out.push_back({Tok::kNumber, word, d});
    } else {
      out.push_back({Tok::kIdent, word});
    }
    i = j;
  }
  out.push_back({Tok::kEnd, ""});
  return out;
}

class Parser {
 public:
  Parser(std::vector<Token> tokens, const Resolver& resolve, std::vector<std::string>* warnings)
      : t_(std::move(tokens)), resolve_(resolve), warnings_(warnings) {}

  Numeric parse() {
    Numeric n = concat();
    if (peek() != Tok::kEnd) throw NotNumeric{"unexpected '" + t_[pos_].text + "'"};
    return n;
  }

 private:
  Tok peek() const { return t_[pos_].kind; }
  const Token& take() { return t_[pos_++]; }

  Numeric concat() {
    Numeric a = range();
    while (peek() == Tok::kConcat) {
      take();
      Numeric b = range();
      Vector r(a.v.size() + b.v.size());
      r << a.v, b.v;
      a = Numeric::of(r);
    }
    return a;
  }

  Numeric range() {
    Numeric a = additive();
    if (peek() == Tok::kRange) {
      take();
      Numeric b = additive();
      if (!a.scalar || !b.scalar) throw ConfigError("the range operator '--' needs two numbers");
      const double lo = a.v[0], hi = b.v[0];
      if (lo != std::floor(lo) || hi != std::floor(hi))
        throw ConfigError("the range operator '--' needs two integers");
      if (hi - lo > 1e7) throw ConfigError("range " + text::format_double(lo) + " -- " +
                                           text::format_double(hi) + " is too long");
      const Eigen::Index n = hi > lo ? static_cast<Eigen::Index>(hi - lo) : 0;
      Vector r(n);
      for (Eigen::Index i = 0; i < n; ++i) r[i] = lo + static_cast<double>(i);
      a = Numeric::of(r);
    }
    return a;
  }

  Numeric additive() {
    Numeric a = multiplicative();
    while (peek() == Tok::kPlus || peek() == Tok::kMinus) {
      const Tok op = take().kind;
      Numeric b = multiplicative();
      if (op == Tok::kPlus && !a.scalar && !b.scalar && a.v.size() != b.v.size()) {
        // Older files concatenate vectors with '+' (config facts, difference 8).
        warnings_->emplace_back(
            "'+' between vectors of different lengths concatenates them; write '++' instead");
        Vector r(a.v.size() + b.v.size());
        r << a.v, b.v;
        a = Numeric::of(r);
        continue;
      }
      a = elementwise(a, b, op == Tok::kPlus ? '+' : '-');
    }
    return a;
  }

  Numeric multiplicative() {
    Numeric a = replication();
    while (peek() == Tok::kTimes) {
      take();
      a = elementwise(a, replication(), '*');
    }
    return a;
  }

  Numeric replication() {
    Numeric a = unary();
    while (peek() == Tok::kRepeat) {
      take();
      Numeric b = unary();
      if (!b.scalar || b.v[0] < 0 || b.v[0] != std::floor(b.v[0]))
        throw ConfigError("the replication operator '**' needs a non-negative integer count");
      // Checked as doubles: converting a count beyond the integer range is undefined, and an
      // empty vector replicated a huge number of times would loop for ever.
      if (b.v[0] > 1e7 || b.v[0] * static_cast<double>(a.v.size()) > 1e7)
        throw ConfigError("replication result is too long");
      const Eigen::Index n = static_cast<Eigen::Index>(b.v[0]);
      Vector r(a.v.size() * n);
      for (Eigen::Index k = 0; k < n; ++k) r.segment(k * a.v.size(), a.v.size()) = a.v;
      a = Numeric::of(r);
    }
    return a;
  }

  Numeric unary() {
    // A loop, not recursion: a long run of signs cannot overflow the stack.
    bool negate = false;
    for (Tok k; (k = peek()) == Tok::kMinus || k == Tok::kPlus; take()) {
      if (k == Tok::kMinus) negate = !negate;
    }
    Numeric a = primary();
    if (negate) a.v = -a.v;
    return a;
  }

  // Bounds the nesting of ( ) and [ ]: the parser is recursive, and a value nested thousands of
  // levels deep would overflow the stack. Such a value is not an expression.
  struct Nested {
    explicit Nested(int* depth) : depth_(depth) {
      if (*depth_ >= kMaxDepth) throw NotNumeric{"brackets nested more than 64 levels deep"};
      ++*depth_;
    }
    ~Nested() { --*depth_; }
    static constexpr int kMaxDepth = 64;
    int* depth_;
  };
  int depth_ = 0;

  Numeric primary() {
    const Token& tok = take();
    switch (tok.kind) {
      case Tok::kNumber: return Numeric::of(tok.number);
      case Tok::kIdent: {
        if (std::optional<Numeric> n = resolve_(tok.text)) return *n;
        if (tok.text == "pi") return Numeric::of(M_PI);
        throw NotNumeric{tok.text};
      }
      case Tok::kLParen: {
        Nested nested(&depth_);
        Numeric n = concat();
        if (take().kind != Tok::kRParen) throw NotNumeric{"missing ')'"};
        return n;
      }
      case Tok::kLBracket: {
        Nested nested(&depth_);
        std::vector<double> items;
        if (peek() != Tok::kRBracket) {
          while (true) {
            Numeric n = concat();
            for (Eigen::Index i = 0; i < n.v.size(); ++i) items.push_back(n.v[i]);
            if (peek() == Tok::kComma) {
              take();
              continue;
            }
            break;
          }
        }
        if (take().kind != Tok::kRBracket) throw NotNumeric{"missing ']'"};
        Vector r(static_cast<Eigen::Index>(items.size()));
        for (size_t i = 0; i < items.size(); ++i) r[static_cast<Eigen::Index>(i)] = items[i];
        return Numeric::of(r);
      }
      case Tok::kEnd: throw NotNumeric{"incomplete expression"};
      default: throw NotNumeric{"unexpected '" + tok.text + "'"};
    }
  }

  static Numeric elementwise(const Numeric& a, const Numeric& b, char op) {
    auto apply = [op](double x, double y) {
      return op == '+' ? x + y : op == '-' ? x - y : x * y;
    };
    if (a.scalar && b.scalar) return Numeric::of(apply(a.v[0], b.v[0]));
    if (!a.scalar && !b.scalar && a.v.size() != b.v.size()) {
      throw ConfigError(std::string("vector size mismatch in '") + op + "': " +
                        text::format_vector(a.v) + " has " + std::to_string(a.v.size()) +
                        " elements, " + text::format_vector(b.v) + " has " +
                        std::to_string(b.v.size()));
    }
    const Eigen::Index n = a.scalar ? b.v.size() : a.v.size();
    Vector r(n);
    for (Eigen::Index i = 0; i < n; ++i)
      r[i] = apply(a.scalar ? a.v[0] : a.v[i], b.scalar ? b.v[0] : b.v[i]);
    return Numeric::of(r);
  }

  std::vector<Token> t_;
  size_t pos_ = 0;
  const Resolver& resolve_;
  std::vector<std::string>* warnings_;
};

}  // namespace

ExpressionResult evaluate_expression(std::string_view text, const Resolver& resolve) {
  ExpressionResult result;
  std::vector<Token> tokens = tokenize(text);
  if (tokens.size() == 1) {
    result.reason = "empty value";
    return result;
  }
  try {
    Parser parser(std::move(tokens), resolve, &result.warnings);
    result.value = parser.parse();
    result.status = ExpressionResult::Status::kNumeric;
  } catch (const NotNumeric& e) {
    result.status = ExpressionResult::Status::kNotNumeric;
    result.reason = e.reason;
  }
  return result;
}

}  // namespace grl
