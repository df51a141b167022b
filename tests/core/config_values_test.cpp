// Typed reads of run-time configuration values (Configuration::get), as components receive them
// from walk() and reconfigure().
#include <gtest/gtest.h>

#include "grl/core/configuration.h"
#include "grl/core/errors.h"

namespace grl {
namespace {

TEST(ConfigurationValues, IntegersReadFromNumbersAndText) {
  const Configuration c{{"a", int64_t{7}}, {"b", 3.0}, {"c", std::string("12")}, {"d", 2.5}};
  EXPECT_EQ(c.get<int64_t>("a"), 7);
  EXPECT_EQ(c.get<int64_t>("b"), 3);
  EXPECT_EQ(c.get<int64_t>("c"), 12);
  EXPECT_THROW(c.get<int64_t>("d"), Error);
}

// Text holding an integral number beyond the 64-bit range used to be converted anyway
// (undefined behaviour); it is refused like the same number given as a double.
TEST(ConfigurationValues, IntegersOutOfRangeAreRefused) {
  const Configuration c{{"big", std::string("1e300")}, {"inf", std::string("inf")},
                        {"dbig", 1e300}, {"edge", std::string("-9.5e18")}};
  EXPECT_THROW(c.get<int64_t>("big"), Error);
  EXPECT_THROW(c.get<int64_t>("inf"), Error);
  EXPECT_THROW(c.get<int64_t>("dbig"), Error);
  EXPECT_THROW(c.get<int64_t>("edge"), Error);
  EXPECT_THROW(c.get<int>("big"), Error);
}

}  // namespace
}  // namespace grl
