#include <gtest/gtest.h>

#include "core/expression.h"
#include "grl/core/errors.h"

namespace grl {
namespace {

Vector eval(const std::string& text) {
  ExpressionResult r = evaluate_expression(text, [](const std::string& id) -> std::optional<Numeric> {
    if (id == "dims") return Numeric::of(3.0);
    if (id == "lo") {
      Vector v(2);
      v << -1, -2;
      return Numeric::of(v);
    }
    return std::nullopt;
  });
  EXPECT_TRUE(r.numeric()) << text << ": " << r.reason;
  return r.value.v;
}

Vector vec(std::initializer_list<double> xs) {
  Vector v(static_cast<Eigen::Index>(xs.size()));
  Eigen::Index i = 0;
  for (double x : xs) v[i++] = x;
  return v;
}

TEST(Expression, MultiplicationBindsTighterThanAddition) {
  EXPECT_EQ(eval("1+2*3"), vec({7}));
  EXPECT_EQ(eval("(1+2)*3"), vec({9}));
  EXPECT_EQ(eval("2*3-1"), vec({5}));
}

TEST(Expression, NegativeNumbersAndExponents) {
  EXPECT_EQ(eval("-1"), vec({-1}));
  EXPECT_EQ(eval("0-1"), vec({-1}));
  EXPECT_EQ(eval("1e-3"), vec({0.001}));
  EXPECT_EQ(eval("[-3, 3]"), vec({-3, 3}));
}

TEST(Expression, VectorsBroadcastConcatenateRangeReplicate) {
  EXPECT_EQ(eval("[1, 2] + 1"), vec({2, 3}));
  EXPECT_EQ(eval("[1, 2] * [3, 4]"), vec({3, 8}));
  EXPECT_EQ(eval("[1, 2] ++ [3]"), vec({1, 2, 3}));
  EXPECT_EQ(eval("0 -- 4"), vec({0, 1, 2, 3}));
  EXPECT_EQ(eval("[1] ** 3"), vec({1, 1, 1}));
  EXPECT_EQ(eval("lo ++ [5]"), vec({-1, -2, 5}));
  EXPECT_EQ(eval("dims+1"), vec({4}));
}

TEST(Expression, SizeMismatchIsAnError) {
  EXPECT_THROW(eval("[1, 2] * [1, 2, 3]"), ConfigError);
}

// A count beyond the integer range used to be converted to an integer (undefined behaviour), and
// an empty vector replicated 1e18 times looped for ever.
TEST(Expression, HugeReplicationCountsAreErrors) {
  EXPECT_THROW(eval("[1] ** 1e300"), ConfigError);
  EXPECT_THROW(eval("[] ** 1000000000000000000"), ConfigError);
  EXPECT_THROW(eval("[1, 2] ** 6000000"), ConfigError);
  EXPECT_EQ(eval("[] ** 3").size(), 0);
  EXPECT_EQ(eval("[1, 2] ** 5").size(), 10);
}

// The parser is recursive: deep nesting is refused (not numeric) instead of overflowing the
// stack, and a long run of signs is read without recursion.
TEST(Expression, DeepNestingIsNotNumericAndSignsAreIterative) {
  const auto none = [](const std::string&) { return std::nullopt; };
  EXPECT_EQ(eval(std::string(64, '(') + "1" + std::string(64, ')')), vec({1}));
  EXPECT_EQ(eval(std::string(64, '[') + "2" + std::string(64, ']')), vec({2}));
  ExpressionResult deep = evaluate_expression(std::string(100000, '(') + "1" + std::string(100000, ')'), none);
  EXPECT_FALSE(deep.numeric());
  EXPECT_NE(deep.reason.find("nested"), std::string::npos) << deep.reason;
  EXPECT_FALSE(evaluate_expression(std::string(65, '[') + "1" + std::string(65, ']'), none).numeric());
  std::string signs;
  for (int i = 0; i < 100001; ++i) signs += "- ";
  EXPECT_EQ(eval(signs + "2"), vec({-2}));  // an odd number of minus signs
  EXPECT_EQ(eval("- + - 3"), vec({3}));
}

TEST(Expression, TextIsNotNumeric) {
  ExpressionResult r = evaluate_expression("hello world", [](const std::string&) { return std::nullopt; });
  EXPECT_FALSE(r.numeric());
}

}  // namespace
}  // namespace grl
