// Several files, inline YAML and path=value overrides merged into one tree: later wins, maps merge
// key by key, and an object whose type changes is replaced.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/probe.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<ConfigTree> tree_of(std::initializer_list<std::string> arguments) {
  ConfigTree::Options options;
  options.seed_given = true;
  auto tree = std::make_unique<ConfigTree>(options);
  for (const std::string& a : arguments) tree->load_argument(a);
  tree->instantiate();
  return tree;
}

std::string error_of(std::initializer_list<std::string> arguments) {
  try {
    tree_of(arguments);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kBase = R"(
p:
  type: testing/probe
  count: 3
  mode: slow
  values: [1, 2, 3]
  generator: {type: random_generator/uniform, lower: 2, upper: 5}
)";

TEST(ConfigMerge, LaterDocumentsWinKeyByKeyAndMapsMergeDeeply) {
  auto tree = std::make_unique<ConfigTree>();
  tree->load_string(kBase, "base.yaml");
  tree->load_string("p: {count: 4, generator: {upper: 9}}\nq: {type: testing/probe}", "more.yaml");
  tree->instantiate();
  auto* p = tree->get<Probe>("p");
  EXPECT_EQ(p->count, 4);      // overridden
  EXPECT_EQ(p->mode, "slow");  // kept from the first document
  EXPECT_EQ(p->values.size(), 3);
  ASSERT_NE(p->generator, nullptr);
  EXPECT_EQ(p->generator->configuration().get<double>("lower"), 2.0);  // kept (deep merge)
  EXPECT_EQ(p->generator->configuration().get<double>("upper"), 9.0);  // overridden
  EXPECT_NE(tree->get<Probe>("q"), nullptr);                           // added
}

TEST(ConfigMerge, ListsAreReplacedWhole) {
  auto tree = std::make_unique<ConfigTree>();
  tree->load_string(kBase, "base.yaml");
  tree->load_string("p: {values: [7]}", "more.yaml");
  tree->instantiate();
  EXPECT_EQ(tree->get<Probe>("p")->values.size(), 1);
  EXPECT_EQ(tree->get<Probe>("p")->values[0], 7);
}

TEST(ConfigMerge, ChangingTheTypeReplacesTheObject) {
  auto tree = std::make_unique<ConfigTree>();
  tree->load_string(kBase, "base.yaml");
  // The probe's parameters (count, mode, ...) would be unknown keys of a generator: they must go.
  tree->load_string("p: {type: random_generator/normal, sigma: 3}", "more.yaml");
  tree->instantiate();
  ASSERT_NE(tree->find("p"), nullptr);
  EXPECT_EQ(tree->find("p")->type_name(), "random_generator/normal");
  EXPECT_EQ(tree->find("p")->configuration().get<double>("sigma"), 3.0);
  EXPECT_EQ(tree->find("p")->configuration().get<double>("mu"), 0.0);

  // Repeating the same type keeps the other parameters.
  auto same = std::make_unique<ConfigTree>();
  same->load_string(kBase, "base.yaml");
  same->load_string("p: {type: testing/probe, count: 1}", "more.yaml");
  same->instantiate();
  EXPECT_EQ(same->get<Probe>("p")->count, 1);
  EXPECT_EQ(same->get<Probe>("p")->mode, "slow");
}

TEST(ConfigMerge, FilesInlineYamlAndOverridesInCommandLineOrder) {
  const fs::path dir = temp_dir("merge");
  std::ofstream(dir / "base.yaml") << kBase;
  std::ofstream(dir / "more.yaml") << "p:\n  count: 5\n  label: from more\n";
  auto tree = tree_of({(dir / "base.yaml").string(), (dir / "more.yaml").string(),
                       "p: {mode: fast, offset: 2}", "p/count=7", "p/generator/lower=-1",
                       "p/values=[4, 5]", "/p/label=overridden"});
  auto* p = tree->get<Probe>("p");
  EXPECT_EQ(p->count, 7);
  EXPECT_EQ(p->mode, "fast");
  EXPECT_EQ(p->offset, 2.0);
  EXPECT_EQ(p->label, "overridden");
  EXPECT_EQ(p->values.size(), 2);
  EXPECT_EQ(p->generator->configuration().get<double>("lower"), -1.0);
  EXPECT_EQ(p->generator->configuration().get<double>("upper"), 5.0);

  // An override before the file it changes is itself overridden by the file.
  auto early = tree_of({"p: {type: testing/probe, count: 9}", (dir / "base.yaml").string()});
  EXPECT_EQ(early->get<Probe>("p")->count, 3);
}

TEST(ConfigMerge, OverridesMayAddParametersAndReplaceObjects) {
  auto tree = tree_of({kBase, "p/ratio=0.25", "p/generator={type: random_generator/normal, mu: 1}",
                       "p/parts=[{type: testing/probe, count: 2}]"});
  auto* p = tree->get<Probe>("p");
  EXPECT_EQ(p->ratio, 0.25);
  EXPECT_EQ(p->generator->type_name(), "random_generator/normal");
  ASSERT_EQ(p->parts.size(), 1u);
  EXPECT_EQ(p->parts[0]->count, 2);
}

TEST(ConfigMerge, OverrideValuesThatAreNotYamlAreText) {
  // '*' and '@' start YAML aliases and reserved tokens; as override values they are plain text.
  auto tree = tree_of({kBase, "p/values=[1, 2] * 3", "p/label=@a+b"});
  EXPECT_EQ(tree->get<Probe>("p")->values.size(), 2);
  EXPECT_EQ(tree->get<Probe>("p")->values[1], 6);
  EXPECT_EQ(tree->get<Probe>("p")->label, "@a+b");
}

TEST(ConfigMerge, OverrideOfAPathThatDoesNotExistSuggestsOne) {
  const std::string e = error_of({kBase, "q/count=3"});
  EXPECT_TRUE(contains(e, "command line")) << e;
  EXPECT_TRUE(contains(e, "override 'q/count'")) << e;
  EXPECT_TRUE(contains(e, "the top level has no 'q'")) << e;
  EXPECT_TRUE(contains(e, "did you mean 'p'?")) << e;
  // The new key itself may be new, but a misspelled parameter is then caught by its object.
  const std::string k = error_of({kBase, "p/cuont=3"});
  EXPECT_TRUE(contains(k, "p/cuont")) << k;
  EXPECT_TRUE(contains(k, "did you mean 'count'?")) << k;
}

TEST(ConfigMerge, MissingFileSuggestsASimilarName) {
  const fs::path dir = temp_dir("missing_file");
  std::ofstream(dir / "pendulum.yaml") << kBase;
  const std::string e = error_of({(dir / "pendulm.yaml").string()});
  EXPECT_TRUE(contains(e, "pendulm.yaml' does not exist")) << e;
  EXPECT_TRUE(contains(e, "did you mean '" + (dir / "pendulum.yaml").string() + "'?")) << e;
}

}  // namespace
}  // namespace grl::testing
