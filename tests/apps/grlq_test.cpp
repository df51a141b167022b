// grlq, the type catalogue: listing, prefixes, one type in detail, JSON, Markdown, and the
// checked-in docs/reference.md being current.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "grl/core/configurable.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

// The system interpreter starts fastest (a version manager's shim may take a second).
const char* kPython = "$( [ -x /usr/bin/python3 ] && echo /usr/bin/python3 || echo python3 )";

int grlq(const std::string& args, std::string* output) {
  return run_command(binary_path("grlq") + " " + args, output);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The first word of every line.
std::vector<std::string> first_words(const std::string& text) {
  std::vector<std::string> out;
  for (const std::string& line : lines_of(text)) {
    std::istringstream in(line);
    std::string word;
    in >> word;
    out.push_back(word);
  }
  return out;
}

// The types grlq lists (the library's). This test binary registers the same types plus test-only
// ones (testing/probe, exporter/test/memory, ...), whose names contain "test".
std::vector<const TypeInfo*> listed_types() {
  std::string out;
  EXPECT_EQ(grlq("", &out), 0) << out;
  std::vector<const TypeInfo*> types;
  for (const std::string& name : first_words(out)) {
    const TypeInfo* t = Registry::instance().find(name);
    EXPECT_NE(t, nullptr) << name << " is listed by grlq but not registered";
    if (t) types.push_back(t);
  }
  return types;
}

size_t listed_with_prefix(const std::string& prefix) {
  size_t n = 0;
  for (const TypeInfo* t : listed_types()) n += t->name.rfind(prefix, 0) == 0;
  return n;
}

TEST(Grlq, ListsEveryTypeWithItsDescription) {
  std::string out;
  ASSERT_EQ(grlq("", &out), 0) << out;
  const std::vector<std::string> lines = lines_of(out);
  const std::vector<std::string> names = first_words(out);
  for (size_t i = 0; i < lines.size(); ++i) {
    const TypeInfo* t = Registry::instance().find(names[i]);
    ASSERT_NE(t, nullptr) << lines[i];
    EXPECT_EQ(t->name, names[i]) << "aliases are not listed: " << lines[i];
    EXPECT_TRUE(contains(lines[i], t->description)) << lines[i];
    if (i > 0) {
      EXPECT_LT(names[i - 1], names[i]) << "not in name order";
    }
  }
  // Every registered type is listed, except the test-only ones of this test binary.
  for (const TypeInfo* t : Registry::instance().types()) {
    if (std::find(names.begin(), names.end(), t->name) == names.end()) {
      EXPECT_TRUE(contains(t->name, "test")) << t->name << " is registered but not listed";
    }
  }
  for (const char* core : {"experiment/online_learning", "predictor/sarsa", "projector/tile_coding",
                           "mapping/policy/value/q", "task/pendulum/swingup"})
    EXPECT_NE(std::find(names.begin(), names.end(), core), names.end()) << core;
}

TEST(Grlq, PrefixListsOnlyMatchingTypes) {
  std::string out;
  ASSERT_EQ(grlq("mapping/policy", &out), 0) << out;
  const std::vector<std::string> lines = lines_of(out);
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines.size(), listed_with_prefix("mapping/policy")) << out;
  for (const std::string& line : lines) EXPECT_EQ(line.rfind("mapping/policy/", 0), 0u) << line;
  EXPECT_TRUE(contains(out, "mapping/policy/random")) << out;
}

TEST(Grlq, OneTypeInDetail) {
  std::string out;
  ASSERT_EQ(grlq("predictor/sarsa", &out), 0) << out;
  EXPECT_TRUE(contains(out, "SARSA on-policy value function predictor")) << out;
  EXPECT_TRUE(contains(out, "Also accepted as: predictor/critic/sarsa")) << out;
  std::string alpha, projector, trace;
  for (const std::string& line : lines_of(out)) {
    std::istringstream in(line);
    std::string name;
    in >> name;
    if (name == "alpha") alpha = line;
    if (name == "projector") projector = line;
    if (name == "trace") trace = line;
  }
  // name, type.role, default, description, range, flags.
  EXPECT_TRUE(contains(alpha, "double")) << alpha;
  EXPECT_TRUE(contains(alpha, "0.2")) << alpha;
  EXPECT_TRUE(contains(alpha, "Learning rate")) << alpha;
  EXPECT_TRUE(contains(alpha, "[0, 1]")) << alpha;
  EXPECT_TRUE(contains(alpha, "online")) << alpha;
  EXPECT_TRUE(contains(projector, "projector.pair")) << projector;
  EXPECT_TRUE(contains(projector, "required")) << projector;
  EXPECT_TRUE(contains(trace, "optional")) << trace;

  // Provided parameters and system flags.
  ASSERT_EQ(grlq("task/pendulum/swingup", &out), 0) << out;
  EXPECT_TRUE(contains(out, "Provided parameters:")) << out;
  EXPECT_TRUE(contains(out, "int.observation_dims")) << out;
  ASSERT_EQ(grlq("mapping/policy/random", &out), 0) << out;
  EXPECT_TRUE(contains(out, "vector.action_min")) << out;
  EXPECT_TRUE(contains(out, "system")) << out;

  // Aliases and shortened names show the same type.
  std::string alias;
  ASSERT_EQ(grlq("predictor/critic/sarsa", &alias), 0) << alias;
  std::string full;
  grlq("predictor/sarsa", &full);
  EXPECT_EQ(alias, full);
}

TEST(Grlq, UnknownTypeIsAnErrorWithAHint) {
  std::string out;
  EXPECT_EQ(grlq("predictor/sarza", &out), 1) << out;
  EXPECT_TRUE(contains(out, "unknown type 'predictor/sarza'")) << out;
  EXPECT_TRUE(contains(out, "did you mean 'predictor/sarsa'?")) << out;
  // A misspelled shortened name is matched against the ends of the names.
  EXPECT_EQ(grlq("sarza", &out), 1) << out;
  EXPECT_TRUE(contains(out, "did you mean 'predictor/sarsa'?")) << out;
}

TEST(Grlq, UsageErrorsExitWithOne) {
  std::string out;
  EXPECT_EQ(grlq("--no-such-option", &out), 1) << out;
  EXPECT_EQ(grlq("--help", &out), 0) << out;
  EXPECT_TRUE(contains(out, "--markdown")) << out;
}

TEST(Grlq, RolesAreListed) {
  std::string out;
  ASSERT_EQ(grlq("--roles", &out), 0) << out;
  EXPECT_TRUE(contains(out, "vector.action_min\n")) << out;
  EXPECT_TRUE(contains(out, "representation.value/action\n")) << out;
}

TEST(Grlq, JsonParsesAndDescribesEveryType) {
  const std::string check =
      "import json, sys\n"
      "types = json.load(sys.stdin)\n"
      "names = [t['name'] for t in types]\n"
      "assert len(names) == " +
      std::to_string(listed_types().size()) +
      ", len(names)\n"
      "sarsa = [t for t in types if t['name'] == 'predictor/sarsa'][0]\n"
      "assert 'predictor/critic/sarsa' in sarsa['aliases']\n"
      "alpha = [p for p in sarsa['parameters'] if p['name'] == 'alpha'][0]\n"
      "assert alpha['default'] == '0.2' and alpha['min'] == 0 and alpha['max'] == 1, alpha\n"
      "assert alpha['mutability'] == 'online' and alpha['kind'] == 'double', alpha\n"
      "proj = [p for p in sarsa['parameters'] if p['name'] == 'projector'][0]\n"
      "assert proj['type'] == 'projector.pair' and proj['optional'] is False, proj\n"
      "task = [t for t in types if t['name'] == 'task/pendulum/swingup'][0]\n"
      "assert any(p['mutability'] == 'provided' for p in task['parameters'])\n"
      "print('ok')\n";
  const std::string script = temp_dir("grlq_json") + "/check.py";
  std::ofstream(script) << check;
  std::string out;
  ASSERT_EQ(run_command(binary_path("grlq") + " --json | " + kPython + " " + script, &out), 0)
      << out;
  EXPECT_EQ(out, "ok\n");
  // A prefix selects types in JSON too.
  ASSERT_EQ(
      run_command(
          binary_path("grlq") + " --json predictor | " + kPython +
              " -c 'import json,sys; d=json.load(sys.stdin); "
              "assert all(t[\"name\"].startswith(\"predictor\") for t in d) and d; print(len(d))'",
          &out),
      0)
      << out;
  EXPECT_EQ(out, std::to_string(listed_with_prefix("predictor")) + "\n");
}

TEST(Grlq, MarkdownHasASectionPerType) {
  std::string out;
  ASSERT_EQ(grlq("--markdown", &out), 0) << out;
  EXPECT_EQ(out.rfind("# GRL type reference", 0), 0u);
  for (const TypeInfo* t : listed_types()) {
    EXPECT_TRUE(contains(out, "\n### " + t->name + "\n\n" + t->description + "\n")) << t->name;
  }
  EXPECT_TRUE(contains(out, "| `alpha` | `double` | 0.2 | [0, 1] | online | Learning rate |"))
      << out;
}

TEST(Grlq, ReferenceDocumentationIsCurrent) {
  std::string out;
  ASSERT_EQ(run_command(binary_path("grlq") + " --markdown 2>/dev/null", &out), 0) << out;
  const std::string checked_in = read_file(source_path("docs/reference.md"));
  const std::string disabled = GRL_DISABLED_ADDONS;
  if (out != checked_in && !disabled.empty())
    GTEST_SKIP()
        << "docs/reference.md documents the build with every add-on; this build leaves out: "
        << disabled;
  EXPECT_TRUE(out == checked_in)
      << "docs/reference.md does not match the types registered in this build. Regenerate it "
         "with\n  "
      << binary_path("grlq") << " --markdown > " << source_path("docs/reference.md")
      << "\nand commit it (after merging, regenerate rather than merge the file by hand).";
}

}  // namespace
}  // namespace grl::testing
