// Configuration errors: each names the file, line and column, the object path, what was expected
// and what was found, and a did-you-mean hint where one applies.
#include <gtest/gtest.h>

#include "core/probe.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

// Checks that `error` contains every part, printing the whole message on failure.
void expect_parts(const std::string& error, std::initializer_list<std::string> parts) {
  EXPECT_FALSE(error.empty()) << "expected an error";
  for (const std::string& part : parts)
    EXPECT_NE(error.find(part), std::string::npos) << "'" << part << "' missing in: " << error;
}

TEST(ConfigErrors, UnknownParameterIsAnErrorWithTheKnownOnesAndAHint) {
  expect_parts(build_error("p:\n  type: testing/probe\n  cuont: 3\n"),
               {"test.yaml:3:3: ", "p/cuont: ", "unknown parameter 'cuont' for testing/probe",
                "expected one of: count, ratio", "(did you mean 'count'?)"});
}

TEST(ConfigErrors, UnknownParameterIsAWarningWhenLenient) {
  auto tree = build("p:\n  type: testing/probe\n  cuont: 3\n  count: 2\n", 0, /*lenient=*/true);
  EXPECT_EQ(tree->get<Probe>("p")->count, 2);
  ASSERT_EQ(tree->warnings().size(), 1u);
  expect_parts(tree->warnings()[0], {"test.yaml:3:3", "p/cuont", "unknown parameter 'cuont'",
                                     "did you mean 'count'?", "ignored"});
  // The ignored key is not written back.
  EXPECT_EQ(tree->dump().find("cuont"), std::string::npos) << tree->dump();
}

TEST(ConfigErrors, MissingRequiredParameterSaysWhatIsExpected) {
  expect_parts(build_error(R"(
env:
  type: environment/modeled
  task: {type: task/pendulum/swingup}
)"),
               {"test.yaml:3:", "env: ", "missing required parameter 'model'",
                "expected an object of type model", "Environment model", "found nothing"});
}

TEST(ConfigErrors, WrongKindOfValue) {
  expect_parts(build_error("p:\n  type: testing/probe\n  count: {a: 1}\n"),
               {"test.yaml:3:10: ", "p/count: ", "expected an integer, found a map"});
  expect_parts(build_error("p:\n  type: testing/probe\n  offset: [1, 2]\n"),
               {"test.yaml:3:", "p/offset: ", "expected a number, found a list"});
  expect_parts(build_error("p:\n  type: testing/probe\n  values: {x: 1}\n"),
               {"test.yaml:3:", "p/values: ", "expected a vector, found a map"});
  expect_parts(build_error("p:\n  type: testing/probe\n  ratio: fast\n"),
               {"test.yaml:3:", "p/ratio: ", "expected a number, found 'fast'"});
  expect_parts(build_error("p:\n  type: testing/probe\n  generator: {lower: 1}\n"),
               {"test.yaml:3:", "p/generator: ", "expected an object of type random_generator",
                "found a map without 'type'"});
  expect_parts(build_error("p:\n  type: testing/probe\n  generator: [1, 2]\n"),
               {"test.yaml:3:", "p/generator: ",
                "expected a single object of type random_generator, found a list"});
  expect_parts(build_error("p:\n  type: testing/probe\n  label: {a: 1}\n"),
               {"test.yaml:3:", "p/label: ", "expected a string, found a map"});
}

TEST(ConfigErrors, ValueOutOfRange) {
  expect_parts(build_error("p:\n  type: testing/probe\n  count: 11\n"),
               {"test.yaml:3:", "p/count: ", "expected an integer in [0, 10], found 11"});
  expect_parts(build_error("p:\n  type: testing/probe\n  ratio: -0.5\n"),
               {"test.yaml:3:", "p/ratio: ", "expected a number in [0, 1], found -0.5"});
  expect_parts(
      build_error("e:\n  type: sampler/epsilon_greedy\n  epsilon: [0.1, 2]\n"),
      {"test.yaml:3:", "e/epsilon: ", "expected vector elements in [0, 1], found 2 at element 1"});
}

TEST(ConfigErrors, ProvidedValuesCannotBeSet) {
  expect_parts(build_error("p:\n  type: testing/probe\n  total: 3\n"),
               {"test.yaml:3:", "p/total: ", "'total' is provided by testing/probe"});
}

TEST(ConfigErrors, YamlSyntaxErrorsHaveLineAndColumn) {
  expect_parts(build_error("p:\n  type: testing/probe\n  values: [1, 2\n"),
               {"test.yaml:4:1: ", "YAML syntax error", "end of sequence flow not found"});
  expect_parts(build_error("p:\n  type: testing/probe\n    count: 3\n"),
               {"test.yaml:3:", "YAML syntax error"});
  expect_parts(build_error("p: {type: testing/probe, count: 3\n"),
               {"test.yaml:", "YAML syntax error"});
  // Text after a complete document is not silently dropped.
  expect_parts(build_error("{p: {type: testing/probe}} extra"), {"test.yaml:1:", "YAML"});
}

TEST(ConfigErrors, DuplicateKeysNameBothLines) {
  expect_parts(build_error("p:\n  type: testing/probe\n  count: 1\n  mode: fast\n  count: 2\n"),
               {"test.yaml:5:3: ", "p: ", "duplicate key 'count'", "first defined at line 3"});
  expect_parts(build_error("p: {type: testing/probe}\np: {type: testing/probe}\n"),
               {"test.yaml:2:1: ", "duplicate key 'p'", "line 1"});
}

TEST(ConfigErrors, TopLevelMustBeAMap) {
  expect_parts(build_error("- 1\n- 2\n"), {"test.yaml:1:", "top level", "must be a map"});
}

TEST(ConfigErrors, ErrorsFromConfigureGetThePathAndTheLocation) {
  // random_generator/uniform checks upper >= lower in configure().
  expect_parts(build_error("x: 1\ng:\n  type: random_generator/uniform\n  lower: 2\n  upper: 1\n"),
               {"test.yaml:3:", "g: ", "'upper' is below 'lower'"});
}

TEST(ConfigErrors, EmptyTypeIsAnError) {
  expect_parts(build_error("p:\n  type:\n"), {"test.yaml:2:", "p: ", "type is empty"});
}

}  // namespace
}  // namespace grl::testing

namespace grl::testing {
namespace {

// Found by fuzzing (grl_fuzz_config): on a stray ',' yaml-cpp reports empty documents without
// end, so loading all documents never returned. The documents are now counted up to two.
TEST(ConfigErrors, StrayCommaIsASyntaxErrorNotAHang) {
  for (const std::string yaml : {" , 1]", ",", "a: 1\n---\nb: 2\n"}) {
    const std::string e = build_error(yaml);
    EXPECT_NE(e.find("expected one document"), std::string::npos) << yaml << " -> " << e;
  }
}

}  // namespace
}  // namespace grl::testing
