// exporter/csv and importer/csv (config facts 4.7, 4.8).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "grl/environments/environment.h"
#include "grl/misc/exporter.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

namespace fs = std::filesystem;

Vector vec(std::initializer_list<double> v) {
  Vector out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

std::string exporter_yaml(const std::string& file, const std::string& extra = "") {
  return "exporter:\n  type: exporter/csv\n  file: " + file + "\n" + extra;
}

TEST(CsvExporter, MeshupRoundTripThroughTheImporter) {
  const std::string dir = temp_dir("csv_roundtrip");
  auto tree = build(exporter_yaml(dir + "/log", "  style: meshup\n") +
                    "importer:\n  type: importer/csv\n  file: " + dir +
                    "/log-learn-0\n"
                    "  fields: reward, observation\n");
  auto* ex = tree->get<Exporter>("exporter");
  ex->init({"observation", "action", "reward"});
  ex->open("learn", false);
  ex->write({vec({1.5, -2.25}), vec({3}), vec({-0.125})});
  ex->write({vec({0.1234567, 1e3}), vec({-3}), vec({7})});
  ex->close();
  const std::string text = read_file(dir + "/log-learn-0.csv");
  EXPECT_EQ(text.substr(0, text.find("DATA:")),
            "COLUMNS:\nobservation[0],\nobservation[1],\naction[0],\nreward[0]\n");
  EXPECT_NE(text.find("   1.500000,   -2.250000,    3.000000,   -0.125000\n"), std::string::npos)
      << text;
  auto* im = tree->get<Importer>("importer");
  im->open("");
  std::vector<Vector> row;
  ASSERT_TRUE(im->read(&row));
  ASSERT_EQ(row.size(), 2u);
  EXPECT_TRUE(row[0].isApprox(vec({-0.125})));
  EXPECT_TRUE(row[1].isApprox(vec({1.5, -2.25})));
  ASSERT_TRUE(im->read(&row));
  EXPECT_NEAR(row[1][0], 0.123457, 1e-12);  // 6 decimals
  EXPECT_EQ(row[1][1], 1000);
  EXPECT_FALSE(im->read(&row));
}

TEST(CsvExporter, HeaderStylesFieldSelectionAndNumbering) {
  const std::string dir = temp_dir("csv_styles");
  auto tree = build("line:\n  type: exporter/csv\n  file: " + dir +
                    "/line\n  fields: reward, observation\n"
                    "none:\n  type: exporter/csv\n  file: " +
                    dir + "/none\n  style: none\n  offset: 5\n");
  auto* line = tree->get<Exporter>("line");
  auto* none = tree->get<Exporter>("none");
  for (Exporter* e : {line, none}) e->init({"observation", "reward"});
  line->open("", false);
  line->write({vec({1, 2}), vec({3})});
  line->close();
  EXPECT_EQ(read_file(dir + "/line-0.csv"),
            "reward[0], observation[0], observation[1]\n   3.000000,    1.000000,    2.000000\n");
  none->open("test", false);
  none->write({vec({1, 2}), vec({3})});
  none->open("test", true);  // appending continues the same file
  none->write({vec({4, 5}), vec({6})});
  none->open("test", false);  // a new run: the next number
  none->write({vec({7, 8}), vec({9})});
  none->close();
  EXPECT_EQ(read_file(dir + "/none-test-5.csv"),
            "   1.000000,    2.000000,    3.000000\n   4.000000,    5.000000,    6.000000\n");
  EXPECT_EQ(read_file(dir + "/none-test-6.csv"), "   7.000000,    8.000000,    9.000000\n");
}

TEST(CsvExporter, VariantFilterAndEnabledFlag) {
  const std::string dir = temp_dir("csv_variant");
  auto tree = build("test_only:\n  type: exporter/csv\n  file: " + dir +
                    "/t\n  variant: test\n"
                    "off:\n  type: exporter/csv\n  file: " +
                    dir + "/off\n  enabled: 0\n");
  auto* t = tree->get<Exporter>("test_only");
  auto* off = tree->get<Exporter>("off");
  for (Exporter* e : {t, off}) e->init({"x"});
  t->open("learn", false);
  t->write({vec({1})});
  t->open("test", false);
  t->write({vec({2})});
  t->close();
  off->open("learn", false);
  off->write({vec({1})});
  off->close();
  EXPECT_FALSE(fs::exists(dir + "/t-learn-0.csv"));
  EXPECT_EQ(read_file(dir + "/t-test-0.csv"), "x[0]\n   2.000000\n");
  EXPECT_FALSE(fs::exists(dir + "/off-learn-0.csv"));
  EXPECT_FALSE(fs::exists(dir + "/off-learn-0.csv.part"));
  // Online change of `enabled`.
  off->reconfigure(Configuration{{"enabled", int64_t(1)}});
  off->open("learn", false);
  off->write({vec({4})});
  off->close();
  EXPECT_TRUE(fs::exists(dir + "/off-learn-0.csv"));
}

TEST(CsvExporter, FilesAppearOnlyWhenComplete) {
  const std::string dir = temp_dir("csv_atomic");
  auto tree = build(exporter_yaml(dir + "/a"));
  auto* ex = tree->get<Exporter>("exporter");
  ex->init({"x"});
  ex->open("learn", false);
  ex->write({vec({1})});
  EXPECT_FALSE(fs::exists(dir + "/a-learn-0.csv"));
  EXPECT_TRUE(fs::exists(dir + "/a-learn-0.csv.part"));
  ex->open("learn", false);  // the next run completes the first file
  EXPECT_TRUE(fs::exists(dir + "/a-learn-0.csv"));
  EXPECT_FALSE(fs::exists(dir + "/a-learn-0.csv.part"));
  ex->write({vec({2})});
  tree.reset();  // destruction completes the rest
  EXPECT_EQ(read_file(dir + "/a-learn-1.csv"), "x[0]\n   2.000000\n");
  EXPECT_FALSE(fs::exists(dir + "/a-learn-1.csv.part"));
}

TEST(CsvExporter, ErrorsNameTheProblem) {
  auto tree = build(exporter_yaml("x", "  fields: obsrevation\n"));
  try {
    tree->get<Exporter>("exporter")->init({"observation", "reward"});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("Requested unregistered field"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("observation"), std::string::npos);
  }
  EXPECT_NE(build_error("exporter:\n  type: exporter/csv\n"), "");
  EXPECT_NE(build_error(exporter_yaml("x", "  style: fancy\n")), "");
}

TEST(CsvImporter, ReadsEveryColumnWithoutAFieldListAndChecksHeaders) {
  const std::string dir = temp_dir("csv_import");
  {
    std::ofstream(dir + "/plain.csv") << "a[0], b[0]\n1, 2\n nan , -3.5\n";
    std::ofstream(dir + "/meshup.csv") << "COLUMNS:\na[0],\nb[0]\nDATA:\n1, 2\n";
    std::ofstream(dir + "/bare.csv") << "4, 5\n";
  }
  auto tree = build("plain:\n  type: importer/csv\n  file: " + dir +
                    "/plain\n"
                    "meshup:\n  type: importer/csv\n  file: " +
                    dir +
                    "/meshup\n"
                    "bare:\n  type: importer/csv\n  file: " +
                    dir +
                    "/bare\n"
                    "strict:\n  type: importer/csv\n  file: " +
                    dir +
                    "/plain\n  fields: a\n"
                    "missing:\n  type: importer/csv\n  file: " +
                    dir + "/meshup\n  fields: c\n");
  std::vector<Vector> row;
  auto* plain = tree->get<Importer>("plain");
  plain->open("");
  ASSERT_TRUE(plain->read(&row));
  EXPECT_TRUE(row[0].isApprox(vec({1, 2})));
  ASSERT_TRUE(plain->read(&row));
  EXPECT_TRUE(std::isnan(row[0][0]));
  EXPECT_EQ(row[0][1], -3.5);
  EXPECT_FALSE(plain->read(&row));
  auto* meshup = tree->get<Importer>("meshup");
  meshup->open("");
  ASSERT_TRUE(meshup->read(&row));
  EXPECT_TRUE(row[0].isApprox(vec({1, 2})));
  auto* bare = tree->get<Importer>("bare");
  bare->open("");
  ASSERT_TRUE(bare->read(&row));
  EXPECT_TRUE(row[0].isApprox(vec({4, 5})));
  try {
    tree->get<Importer>("strict")->open("");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("COLUMNS"), std::string::npos);
  }
  EXPECT_THROW(tree->get<Importer>("missing")->open(""), ConfigError);
}

TEST(CsvImporter, StaticImportersTakeTheirFieldsFromTheUser) {
  const std::string err = build_error(
      "p:\n  type: projector/tile_coding\n  resolution: [1]\n  memory: 1024\n"
      "r:\n  type: representation/parameterized/linear\n  memory: 1024\n"
      "s:\n  type: predictor/sarsa\n  projector: p\n  representation: r\n"
      "  importer:\n    type: importer/csv\n    file: x\n    fields: observation\n");
  EXPECT_NE(err.find("Tried to specify fields of static importer"), std::string::npos) << err;
}

TEST(CsvExporter, ModeledEnvironmentWritesEveryTransition) {
  const std::string dir = temp_dir("csv_env");
  auto tree = build(
      "environment:\n  type: environment/modeled\n  model:\n    type: model/windy\n"
      "  task:\n    type: task/windy/movement\n  exporter:\n    type: exporter/csv\n"
      "    file: " +
      dir +
      "/env\n    style: meshup\n    fields: state, action, reward, terminal\n"
      "importer:\n  type: importer/csv\n  file: " +
      dir +
      "/env-learn-0\n"
      "  fields: state, action, reward, terminal\n");
  auto* env = tree->get<Environment>("environment");
  Observation obs;
  for (int episode = 0; episode < 2; ++episode) {
    env->start(0, &obs);
    int t = 0;
    for (int a : {2, 2, 2}) {
      double r;
      env->step(vec({double(a)}), &obs, &r, &t);
    }
  }
  tree->get<Exporter>("environment/exporter")->close();
  auto* im = tree->get<Importer>("importer");
  im->open("");
  std::vector<Vector> row;
  int rows = 0;
  while (im->read(&row)) {
    ++rows;
    EXPECT_EQ(row[0].size(), 3);
  }
  EXPECT_EQ(rows, 2 * 4);  // one start row and three transitions per episode, appended
}

}  // namespace
}  // namespace grl::testing
