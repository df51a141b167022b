// Includes of other .yaml files, `$NAME` / `$@` substitution and `@` verbatim values.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/probe.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

std::unique_ptr<ConfigTree> build_file(const std::string& file) {
  ConfigTree::Options options;
  options.seed_given = true;
  auto tree = std::make_unique<ConfigTree>(options);
  tree->load_file(file);
  tree->instantiate();
  return tree;
}

std::string build_file_error(const std::string& file) {
  try {
    build_file(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigIncludes, ValueNamingAYamlFileIsReplacedByItsContentsRelativeToTheIncluder) {
  const fs::path dir = temp_dir("includes");
  write(dir / "top/main.yaml", R"(
p:
  type: testing/probe
  count: 2
  generator: parts/generator.yaml
  parts:
    - parts/probe.yaml
    - {type: testing/probe, count: 1}
)");
  write(dir / "top/parts/generator.yaml", "type: random_generator/uniform\nlower: -1\nupper: 1\n");
  // An included file includes another one, relative to itself.
  write(dir / "top/parts/probe.yaml", "type: testing/probe\ncount: 3\nparts: [nested/leaf.yaml]\n");
  write(dir / "top/parts/nested/leaf.yaml", "type: testing/probe\ncount: 4\n");

  auto tree = build_file((dir / "top/main.yaml").string());
  auto* p = tree->get<Probe>("p");
  ASSERT_NE(p, nullptr);
  ASSERT_NE(p->generator, nullptr);
  EXPECT_EQ(p->generator->path(), "p/generator");
  EXPECT_EQ(p->generator->configuration().get<double>("lower"), -1.0);
  ASSERT_EQ(p->parts.size(), 2u);
  EXPECT_EQ(p->parts[0]->count, 3);
  ASSERT_EQ(p->parts[0]->parts.size(), 1u);
  EXPECT_EQ(p->parts[0]->parts[0]->count, 4);
  EXPECT_EQ(p->parts[0]->parts[0]->path(), "p/parts/0/parts/0");
  EXPECT_EQ(std::get<int64_t>(*tree->value("p/total")), 2 + 3 + 4 + 1);
}

TEST(ConfigIncludes, ErrorsInsideAnIncludedFileNameThatFile) {
  const fs::path dir = temp_dir("include_error");
  write(dir / "main.yaml", "p:\n  type: testing/probe\n  generator: gen.yaml\n");
  write(dir / "gen.yaml", "type: random_generator/uniform\nlowr: 3\n");
  const std::string e = build_file_error((dir / "main.yaml").string());
  EXPECT_TRUE(contains(e, "gen.yaml:2:1")) << e;
  EXPECT_TRUE(contains(e, "p/generator/lowr")) << e;
  EXPECT_TRUE(contains(e, "did you mean 'lower'?")) << e;
}

TEST(ConfigIncludes, IncludeCycleIsAnError) {
  const fs::path dir = temp_dir("include_cycle");
  write(dir / "a.yaml", "p:\n  type: testing/probe\n  parts: [b.yaml]\n");
  write(dir / "b.yaml", "type: testing/probe\nparts: [a.yaml]\n");
  const std::string e = build_file_error((dir / "a.yaml").string());
  EXPECT_TRUE(contains(e, "include cycle")) << e;
  EXPECT_TRUE(contains(e, "a.yaml")) << e;
}

TEST(ConfigIncludes, MisspelledIncludeWhereAnObjectIsExpectedSuggestsTheFile) {
  const fs::path dir = temp_dir("include_typo");
  write(dir / "main.yaml", "p:\n  type: testing/probe\n  generator: parts/genrator.yaml\n");
  write(dir / "parts/generator.yaml", "type: random_generator/uniform\n");
  const std::string e = build_file_error((dir / "main.yaml").string());
  EXPECT_TRUE(contains(e, "main.yaml:3:14: ")) << e;
  EXPECT_TRUE(contains(e, "p/generator: ")) << e;
  EXPECT_TRUE(contains(e, "expected an object of type random_generator")) << e;
  EXPECT_TRUE(contains(e, "not an existing file")) << e;
  EXPECT_TRUE(contains(e, "did you mean '" + (dir / "parts/generator.yaml").string() + "'?")) << e;
}

TEST(ConfigIncludes, MissingYamlFileStaysText) {
  auto tree = build("p: {type: testing/probe, label: not_there.yaml}");
  EXPECT_EQ(tree->get<Probe>("p")->label, "not_there.yaml");
}

TEST(ConfigSubstitution, EnvironmentVariablesAreSubstituted) {
  ::setenv("GRL_TEST_LABEL", "abc", 1);
  ::setenv("GRL_TEST_COUNT", "4", 1);
  ::unsetenv("GRL_TEST_UNSET");
  auto tree = build(R"(
p:
  type: testing/probe
  label: $GRL_TEST_LABEL-x-$GRL_TEST_UNSET-$run
  count: $GRL_TEST_COUNT + 1
)");
  // Unset names (and $run, which online_learning substitutes itself) stay as written.
  EXPECT_EQ(tree->get<Probe>("p")->label, "abc-x-$GRL_TEST_UNSET-$run");
  EXPECT_EQ(tree->get<Probe>("p")->count, 5);
}

TEST(ConfigSubstitution, DollarAtIsTheDirectoryOfTheFile) {
  const fs::path dir = temp_dir("dollar_at");
  write(dir / "sub/main.yaml",
        "p:\n  type: testing/probe\n  label: $@/data\n  parts: [$@/part.yaml]\n");
  write(dir / "sub/part.yaml", "type: testing/probe\nlabel: $@/inner\n");
  const std::string file = (dir / "sub/main.yaml").string();
  auto tree = build_file(file);
  EXPECT_EQ(tree->get<Probe>("p")->label, (dir / "sub").string() + "/data");
  ASSERT_EQ(tree->get<Probe>("p")->parts.size(), 1u);
  EXPECT_EQ(tree->get<Probe>("p")->parts[0]->label, (dir / "sub").string() + "/inner");
  // Inline YAML has no file: '$@' is the current directory.
  EXPECT_EQ(build("p: {type: testing/probe, label: $@/x}")->get<Probe>("p")->label, "./x");
}

TEST(ConfigSubstitution, AtValuesAreKeptVerbatim) {
  auto tree = build(R"(
vars: {n: 3}
p: {type: testing/probe, label: "@vars/n + 1"}
q: {type: testing/probe, label: vars/n}
)");
  EXPECT_EQ(tree->get<Probe>("p")->label, "@vars/n + 1");
  // Without '@' a string that is a path takes the value found there.
  EXPECT_EQ(tree->get<Probe>("q")->label, "3");
  const std::string e = build_error("p: {type: testing/probe, count: \"@3\"}");
  EXPECT_TRUE(contains(e, "p/count")) << e;
  EXPECT_TRUE(contains(e, "expected an integer, found verbatim text '@3'")) << e;
}

}  // namespace
}  // namespace grl::testing
