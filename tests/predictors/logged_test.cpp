// The optional exporter (transition log) and importer (pre-training) that every predictor has:
// a log written while learning, imported into a fresh predictor at the start of a run,
// reproduces the learned values.
#include <filesystem>
#include <map>

#include "chain_mdp.h"
#include "grl/core/configurable.h"
#include "grl/misc/exporter.h"

namespace grl::testing {
namespace {

// In-memory transition logs shared by the exporter and importer below (keyed by `file`).
std::map<std::string, std::vector<std::vector<Vector>>>& logs() {
  static std::map<std::string, std::vector<std::vector<Vector>>> store;
  return store;
}

class MemoryExporter : public Exporter {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Str("file", "Log name", "log"));
  }
  void configure(Configuration& config) override { file_ = config.get<std::string>("file"); }
  void init(const std::vector<std::string>& fields) override { fields_ = fields; }
  void open(const std::string& variant, bool append) override {
    if (!append) logs()[file_].clear();
  }
  void write(const std::vector<Vector>& values) override { logs()[file_].push_back(values); }

  std::vector<std::string> fields_;

 private:
  std::string file_;
};

class MemoryImporter : public Importer {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Str("file", "Log name", "log"));
  }
  void configure(Configuration& config) override { file_ = config.get<std::string>("file"); }
  void init(const std::vector<std::string>& fields) override {}
  void open(const std::string& variant) override { row_ = 0; }
  bool read(std::vector<Vector>* values) override {
    const auto& rows = logs()[file_];
    if (row_ >= rows.size()) return false;
    *values = rows[row_++];
    return true;
  }

 private:
  std::string file_;
  size_t row_ = 0;
};

GRL_REGISTER_TYPE(MemoryExporter, "exporter/test/memory", "In-memory transition log (tests only)");
GRL_REGISTER_TYPE(MemoryImporter, "importer/test/memory",
                  "In-memory transition log reader (tests only)");

struct Case {
  const char* name;
  std::string
      yaml;  // representations + a predictor at `predictor` with LOG in place of its logging keys
  std::vector<std::string> representations;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<Case> cases() {
  return {
      {"td",
       rep("v") + R"(
predictor: {type: predictor/td, alpha: 0.5, gamma: 0.9, lambda: 0.5, projector: state, representation: v,
            trace: {type: trace/enumerated/replacing}, LOG}
)",
       {"v"}},
      {"sarsa",
       rep("q") + R"(
predictor: {type: predictor/sarsa, alpha: 0.5, gamma: 0.9, lambda: 0.5, projector: pair, representation: q,
            trace: {type: trace/enumerated/accumulating}, LOG}
)",
       {"q"}},
      {"qv",
       rep("q") + rep("v") + R"(
predictor: {type: predictor/qv, alpha: 0.5, beta: 0.3, gamma: 0.9, lambda: 0.5, q_projector: pair,
            q_representation: q, v_projector: state, v_representation: v, trace: {type: trace/enumerated/replacing}, LOG}
)",
       {"q", "v"}},
      {"ac_action",
       rep("v") + rep("u") + R"(
predictor: {type: predictor/ac/action, alpha: 0.5, beta: 0.2, gamma: 0.9, lambda: 0.5, critic_projector: state,
            critic_representation: v, critic_trace: {type: trace/enumerated/replacing}, actor_projector: state,
            actor_representation: u, LOG}
)",
       {"v", "u"}},
  };
}

std::string with_log(std::string yaml, const std::string& log) {
  const size_t pos = yaml.find("LOG");
  return yaml.replace(pos, 3, log);
}

// Two episodes that end in absorbing states (so the importer sees the episode boundaries).
void learn(Predictor& p) {
  for (int episode = 0; episode < 2; ++episode) {
    p.finalize();
    p.update(transition(0, {1}, 1, 1, {0}));
    p.update(transition(1, {0}, -1, 2, {1}));
    p.update(transition(2, {1}, 0.5, 1, {1}));
    p.update(transition(1, {1}, 2, 2, {}, true));
  }
}

std::vector<double> values(Chain& c, const Case& k) {
  std::vector<double> out;
  for (const std::string& r : k.representations) {
    for (double s : {0.0, 1.0, 2.0}) {
      if (c.representation(r).outputs() == 1 && r != "q") out.push_back(c.v(r, s));
      if (r == "q")
        for (double a : {0.0, 1.0}) out.push_back(c.q(r, s, a));
    }
  }
  return out;
}

class LoggedPredictorTest : public ::testing::TestWithParam<Case> {};

TEST_P(LoggedPredictorTest, ImportedLogReproducesTheLearnedValues) {
  const Case& k = GetParam();
  const std::string log = std::string("log_") + k.name;
  Chain learner(with_log(k.yaml, "exporter: {type: exporter/test/memory, file: " + log + "}"));
  learner.tree().find("predictor")->reset(0);
  learn(learner.predictor());
  const std::vector<double> learned = values(learner, k);

  // The log has one row per transition: observation, action, reward, next observation, next
  // action (NaN after an absorbing transition).
  const auto& rows = logs()[log];
  ASSERT_EQ(rows.size(), 8u);
  ASSERT_EQ(rows[0].size(), 5u);
  EXPECT_EQ(rows[1][0], vec({1}));
  EXPECT_EQ(rows[1][1], vec({0}));
  EXPECT_EQ(rows[1][2], vec({-1}));
  EXPECT_EQ(rows[1][3], vec({2}));
  EXPECT_EQ(rows[1][4], vec({1}));
  EXPECT_TRUE(std::isnan(rows[3][4][0]));

  // A fresh predictor (all values 0) pre-trains from the log when its run starts.
  Chain student(with_log(k.yaml, "importer: {type: importer/test/memory, file: " + log + "}"));
  EXPECT_NE(values(student, k), learned);
  student.tree().find("predictor")->reset(0);
  const std::vector<double> imported = values(student, k);
  ASSERT_EQ(imported.size(), learned.size());
  for (size_t i = 0; i < learned.size(); ++i) EXPECT_NEAR(imported[i], learned[i], 1e-12) << i;
}

TEST_P(LoggedPredictorTest, PretrainingIsNotExportedAgain) {
  const Case& k = GetParam();
  const std::string log = std::string("again_") + k.name;
  Chain learner(with_log(k.yaml, "exporter: {type: exporter/test/memory, file: " + log + "}"));
  learn(learner.predictor());
  const std::string copy = log + "_copy";
  Chain both(with_log(k.yaml, "importer: {type: importer/test/memory, file: " + log +
                                  "}, exporter: {type: exporter/test/memory, file: " + copy + "}"));
  both.tree().find("predictor")->reset(0);
  EXPECT_TRUE(logs()[copy].empty());
  both.predictor().update(transition(0, {0}, 1, 1, {0}));
  EXPECT_EQ(logs()[copy].size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Predictors, LoggedPredictorTest, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return std::string(info.param.name); });

// The same round trip through the CSV exporter and importer.
TEST(LoggedPredictor, CsvLogRoundTrip) {
  const Case k = cases()[0];
  const std::string dir = temp_dir("logged_csv");
  std::vector<double> learned;
  {
    // Destroying the tree closes the log.
    Chain learner(
        with_log(k.yaml, "exporter: {type: exporter/csv, file: " + dir + "/log, style: meshup}"));
    learner.tree().find("predictor")->reset(0);
    learn(learner.predictor());
    learned = values(learner, k);
  }
  std::string written;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".csv") written = entry.path().string();
  ASSERT_FALSE(written.empty()) << "no .csv file in " << dir;
  written.resize(written.size() - 4);
  Chain student(with_log(k.yaml, "importer: {type: importer/csv, file: " + written + "}"));
  student.tree().find("predictor")->reset(0);
  const std::vector<double> imported = values(student, k);
  ASSERT_EQ(imported.size(), learned.size());
  for (size_t i = 0; i < learned.size(); ++i) EXPECT_NEAR(imported[i], learned[i], 1e-5) << i;
}

}  // namespace
}  // namespace grl::testing
