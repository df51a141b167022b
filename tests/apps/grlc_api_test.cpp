// grlc's JSON API without a browser: the catalogue against the registry, YAML <-> JSON, validation
// errors at the parameter, saving YAML that grld runs, and runs of grld with their curve.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "api.h"
#include "grl/core/configurable.h"
#include "grl/core/tree.h"
#include "grl/visualizations/canvas.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

namespace fs = std::filesystem;
using grlc::Json;

const Json* find_type(const Json& catalogue, const std::string& name) {
  for (const Json& t : catalogue.items())
    if (t.at("name").str() == name) return &t;
  return nullptr;
}

const Json* find_param(const Json& params, const std::string& name) {
  for (const Json& p : params.items())
    if (p.at("name").str() == name) return &p;
  return nullptr;
}

// The configuration as grld resolves it (every parameter, defaults included).
std::string resolved(const std::string& yaml) {
  ConfigTree tree;
  tree.load_string(yaml, "");
  tree.instantiate();
  return tree.dump();
}

Json sarsa_config() {
  return grlc::config_from_yaml(read_file(source_path("cfg/pendulum/sarsa_tc.yaml")));
}

// A valid pendulum configuration that runs in a moment: 22 trials, two of them tests.
Json short_config(const std::string& trials) {
  Json config = sarsa_config();
  Json& e = config["experiment"];
  e["trials"] = trials;
  e["output"] = "short";
  e["agent"]["policy"]["projector"]["memory"] = "65536";
  return config;
}

grlc::Response call(grlc::Api& api, const std::string& method, const std::string& path,
                    const Json& body = Json(), const std::string& query = "") {
  return api.handle(method, path, query, body.is_null() ? "" : body.dump());
}

TEST(GrlcJson, ParsesAndWritesBackInOrder) {
  const Json j = Json::parse(R"({"b": [1, 2.5, "x\n\u00e9"], "a": {"t": true, "n": null}})");
  ASSERT_TRUE(j.is_object());
  ASSERT_EQ(j.members().size(), 2u);
  EXPECT_EQ(j.members()[0].first, "b");  // insertion order, not sorted
  EXPECT_EQ(j.at("b").items()[1].as_number(), 2.5);
  EXPECT_EQ(j.at("b").items()[2].as_string(), "x\n\xc3\xa9");
  EXPECT_TRUE(j.at("a").at("t").as_bool());
  EXPECT_TRUE(j.at("a").at("n").is_null());
  EXPECT_EQ(j.dump(), "{\"b\":[1,2.5,\"x\\n\xc3\xa9\"],\"a\":{\"t\":true,\"n\":null}}");
  EXPECT_THROW(Json::parse("{\"a\": }"), std::runtime_error);
  EXPECT_THROW(Json::parse("[1, 2] x"), std::runtime_error);
}

TEST(GrlcCatalogue, ListsEveryRegisteredTypeWithItsDeclaration) {
  const Json catalogue = grlc::catalogue();
  const auto types = Registry::instance().types();
  ASSERT_EQ(catalogue.size(), types.size());
  for (const TypeInfo* t : types) {
    const Json* entry = find_type(catalogue, t->name);
    ASSERT_NE(entry, nullptr) << t->name;
    EXPECT_EQ(entry->at("description").str(), t->description);
    EXPECT_EQ(entry->at("parameters").size(), t->request("").size()) << t->name;
  }
  const Json* sarsa = find_type(catalogue, "predictor/sarsa");
  ASSERT_NE(sarsa, nullptr);
  const Json* alpha = find_param(sarsa->at("parameters"), "alpha");
  ASSERT_NE(alpha, nullptr);
  EXPECT_EQ(alpha->at("kind").str(), "double");
  EXPECT_EQ(alpha->at("default").str(), "0.2");
  EXPECT_EQ(alpha->at("min").as_number(), 0);
  EXPECT_EQ(alpha->at("max").as_number(), 1);
  EXPECT_EQ(alpha->at("mutability").str(), "online");
  const Json* projector = find_param(sarsa->at("parameters"), "projector");
  ASSERT_NE(projector, nullptr);
  EXPECT_EQ(projector->at("base").str(), "projector");
  EXPECT_EQ(projector->at("role").str(), "pair");
  EXPECT_FALSE(projector->at("optional").as_bool());
}

TEST(GrlcCatalogue, GivesTheParametersOfRoleDependentRequests) {
  // discretizer/uniform spans actions by default and states when requested as "observation"
  // (solver/vi asks for discretizer.observation).
  const Json catalogue = grlc::catalogue();
  const Json* uniform = find_type(catalogue, "discretizer/uniform");
  ASSERT_NE(uniform, nullptr);
  EXPECT_EQ(find_param(uniform->at("parameters"), "min")->at("type").str(), "vector.action_min");
  const Json& observation = uniform->at("roles").at("observation");
  ASSERT_TRUE(observation.is_array());
  EXPECT_EQ(find_param(observation, "min")->at("type").str(), "vector.observation_min");
  EXPECT_EQ(find_param(observation, "min")->at("mutability").str(), "system");
  // Requested as "action" it declares what role "" declares, so no separate list.
  EXPECT_FALSE(uniform->at("roles").has("action"));
}

TEST(GrlcYaml, RoundTripsTheReferenceConfiguration) {
  const std::string yaml = read_file(source_path("cfg/pendulum/sarsa_tc.yaml"));
  const Json config = grlc::config_from_yaml(yaml);
  const Json& policy = config.at("experiment").at("agent").at("policy");
  EXPECT_EQ(policy.at("type").str(), "mapping/policy/value/q");
  EXPECT_EQ(policy.at("projector").at("resolution").str(), "[0.31415, 3.1415, 3]");
  EXPECT_EQ(config.at("experiment").at("test_agent").at("policy").at("projector").str(),
            "experiment/agent/policy/projector");
  const std::string written = grlc::config_to_yaml(config);
  EXPECT_NE(written.find("resolution: [0.31415, 3.1415, 3]"), std::string::npos) << written;
  EXPECT_EQ(resolved(written), resolved(yaml));
}

TEST(GrlcValidate, AcceptsTheReferenceAndReportsResolvedValues) {
  const Json result = grlc::validate(sarsa_config());
  ASSERT_TRUE(result.at("ok").as_bool()) << result.at("error").at("text").str();
  const Json& values = result.at("values");
  // Provided by the swing-up task (maximum voltage 3) and the system value it gives the
  // discretizer's range.
  EXPECT_EQ(values.at("experiment/environment/task/action_max").str(), "[3]");
  EXPECT_EQ(values.at("experiment/environment/task/action_min").str(), "[-3]");
  EXPECT_EQ(values.at("experiment/agent/policy/discretizer/max").str(), "[3]");
  // A default the file leaves out.
  EXPECT_EQ(values.at("experiment/test_trials").str(), "1");
  EXPECT_EQ(values.at("experiment/agent/predictor/alpha").str(), "0.2");
}

TEST(GrlcValidate, LeavesSystemParametersToTheirSingleProvidedValue) {
  Json config = sarsa_config();
  Json& discretizer = config["experiment"]["agent"]["policy"]["discretizer"];
  discretizer.erase("min");
  discretizer.erase("max");
  const Json result = grlc::validate(config);
  ASSERT_TRUE(result.at("ok").as_bool()) << result.at("error").at("text").str();
  EXPECT_EQ(result.at("values").at("experiment/agent/policy/discretizer/min").str(), "[-3]");
  EXPECT_EQ(result.at("yaml").str().find("action_min"), std::string::npos);
}

TEST(GrlcValidate, ReportsAWrongValueAtItsParameter) {
  Json config = sarsa_config();
  config["experiment"]["agent"]["predictor"]["alpha"] = "fast";
  const Json result = grlc::validate(config);
  EXPECT_FALSE(result.at("ok").as_bool());
  EXPECT_EQ(result.at("error").at("path").str(), "experiment/agent/predictor/alpha");
  EXPECT_NE(result.at("error").at("message").str().find("'fast'"), std::string::npos)
      << result.at("error").at("message").str();

  config["experiment"]["agent"]["predictor"]["alpha"] = "1.5";
  const Json range = grlc::validate(config);
  EXPECT_EQ(range.at("error").at("path").str(), "experiment/agent/predictor/alpha");
  EXPECT_NE(range.at("error").at("message").str().find("[0, 1]"), std::string::npos);
}

TEST(GrlcValidate, ReportsAMissingRequiredObjectAtThatParameter) {
  Json config = sarsa_config();
  config["experiment"]["agent"]["predictor"].erase("representation");
  const Json result = grlc::validate(config);
  EXPECT_FALSE(result.at("ok").as_bool());
  EXPECT_EQ(result.at("error").at("path").str(), "experiment/agent/predictor/representation");
  // Objects built before the error still report their values.
  EXPECT_EQ(result.at("values").at("experiment/environment/task/action_max").str(), "[3]");
}

TEST(GrlcValidate, SuggestsTheTypeMeantByATypo) {
  Json config = sarsa_config();
  config["experiment"]["agent"]["policy"]["sampler"]["type"] = "sampler/epsilon_greedyy";
  const Json result = grlc::validate(config);
  EXPECT_FALSE(result.at("ok").as_bool());
  EXPECT_EQ(result.at("error").at("path").str(), "experiment/agent/policy/sampler");
  EXPECT_NE(result.at("error").at("hint").str().find("sampler/epsilon_greedy"), std::string::npos)
      << result.at("error").at("text").str();
}

TEST(GrlcValidate, AnEmptyConfigurationHasNoExperiment) {
  const Json result = grlc::validate(Json::object());
  EXPECT_FALSE(result.at("ok").as_bool());
  EXPECT_NE(result.at("error").at("message").str().find("experiment"), std::string::npos);
}

TEST(GrlcApi, ServesTheCatalogueAndRejectsBadRequests) {
  grlc::Api api("", binary_path("grld"));
  const grlc::Response r = call(api, "GET", "/api/catalogue");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(Json::parse(r.body).size(), Registry::instance().types().size());
  EXPECT_EQ(api.handle("POST", "/api/validate", "", "{not json").status, 400);
  EXPECT_EQ(call(api, "GET", "/api/nothing").status, 404);
  const Json no_file = Json::parse(call(api, "POST", "/api/save",
                                        [] {
                                          Json b = Json::object();
                                          b["config"] = Json::object();
                                          return b;
                                        }())
                                       .body);
  EXPECT_FALSE(no_file.at("ok").as_bool());
}

TEST(GrlcApi, SavesYamlThatGrldRunsUnchanged) {
  const std::string dir = temp_dir("grlc_save");
  const std::string file = dir + "/made.yaml";
  grlc::Api api(file, binary_path("grld"));
  // A file that does not exist yet: an empty configuration.
  const Json empty = Json::parse(call(api, "GET", "/api/config").body);
  EXPECT_EQ(empty.at("config").size(), 0u);
  EXPECT_EQ(empty.at("file").str(), file);

  Json body = Json::object();
  body["config"] = sarsa_config();
  const Json saved = Json::parse(call(api, "POST", "/api/save", body).body);
  ASSERT_TRUE(saved.at("saved").as_bool());
  EXPECT_TRUE(saved.at("ok").as_bool());
  ASSERT_TRUE(fs::exists(file));
  EXPECT_EQ(resolved(read_file(file)),
            resolved(read_file(source_path("cfg/pendulum/sarsa_tc.yaml"))));
  std::string out;
  EXPECT_EQ(run_command("cd " + dir + " && " + binary_path("grld") + " --dry-run " + file, &out), 0)
      << out;
  // Loading it again gives the same configuration JSON.
  const Json loaded = Json::parse(call(api, "GET", "/api/config").body);
  EXPECT_EQ(loaded.at("config").dump(), sarsa_config().dump());
}

TEST(GrlcApi, RunsGrldAndCollectsTheLearningCurve) {
  const std::string dir = temp_dir("grlc_run");
  grlc::Api api(dir + "/short.yaml", binary_path("grld"), dir);
  Json body = Json::object();
  body["config"] = short_config("22");
  const Json started = Json::parse(call(api, "POST", "/api/run", body).body);
  ASSERT_TRUE(started.at("started").as_bool()) << started.dump();
  api.runner().wait();
  const Json status = Json::parse(call(api, "GET", "/api/status", Json(), "from=0").body);
  EXPECT_EQ(status.at("state").str(), "finished") << status.at("stderr").str();
  EXPECT_EQ(status.at("exit_code").as_number(), 0);
  EXPECT_EQ(status.at("trials").as_number(), 20);  // learning trials: 22 less 2 tests
  // The test trials after every 10 learning trials are the reported episodes, numbered by the
  // learning trials before them (config facts 4.1): 10 and 20.
  const Json& points = status.at("points");
  ASSERT_EQ(points.size(), 2u) << status.dump();
  EXPECT_EQ(points.items()[0].items()[1].as_number(), 10);
  EXPECT_EQ(points.items()[1].items()[1].as_number(), 20);
  // The returns are those grld wrote to its output file.
  std::ifstream in(dir + "/short-0.txt");
  std::vector<double> returns;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    double trial, steps, ret;
    if (is >> trial >> steps >> ret) returns.push_back(ret);
  }
  ASSERT_EQ(returns.size(), 2u);
  EXPECT_EQ(points.items()[0].items()[2].as_number(), returns[0]);
  EXPECT_EQ(points.items()[1].items()[2].as_number(), returns[1]);
  // Points from an index: only the new ones.
  const Json later = Json::parse(call(api, "GET", "/api/status", Json(), "from=1").body);
  EXPECT_EQ(later.at("points").size(), 1u);
}

TEST(GrlcApi, ListsAndServesThePicturesARunWrites) {
  const std::string dir = temp_dir("grlc_pictures");
  fs::create_directories(dir + "/pics");
  // A picture left over from an earlier run is not shown.
  std::ofstream(dir + "/pics/old.png") << "stale";
  fs::last_write_time(dir + "/pics/old.png",
                      fs::file_time_type::clock::now() - std::chrono::hours(1));
  grlc::Api api(dir + "/vis.yaml", binary_path("grld"), dir);
  Json config = short_config("22");
  Json visualizer = Json::object();
  visualizer["type"] = "visualizer/file";
  visualizer["output"] = "pics";  // relative to the run directory
  visualizer["interval"] = "0";
  visualizer["steps"] = "1000";
  visualizer["frames"] = "1";
  visualizer["height"] = "64";
  config["visualizer"] = visualizer;
  Json pendulum = Json::object();
  pendulum["type"] = "visualization/pendulum";
  pendulum["state"] = "experiment/environment/state";
  config["visualization"] = pendulum;
  Json body = Json::object();
  body["config"] = config;
  const Json started = Json::parse(call(api, "POST", "/api/run", body).body);
  ASSERT_TRUE(started.at("started").as_bool()) << started.dump();
  api.runner().wait();
  const Json status = Json::parse(call(api, "GET", "/api/status", Json(), "from=0").body);
  ASSERT_EQ(status.at("state").str(), "finished") << status.at("stderr").str();
  // 22 episodes of 100 steps: frames after 1000 and 2000 steps and at the end; the newest is
  // listed.
  const Json& pictures = status.at("pictures");
  ASSERT_EQ(pictures.size(), 1u) << status.dump();
  const Json& p = pictures.items()[0];
  EXPECT_EQ(p.at("visualizer").str(), "visualizer");
  EXPECT_EQ(p.at("title").str(), "visualization");
  EXPECT_EQ(p.at("file").str(), "visualization-000003.png");
  EXPECT_EQ(p.at("frame").as_number(), 3);
  const grlc::Response png =
      call(api, "GET", "/api/picture", Json(), "source=0&file=" + p.at("file").str());
  EXPECT_EQ(png.status, 200);
  EXPECT_EQ(png.content_type, "image/png");
  EXPECT_EQ(png.body, read_file(dir + "/pics/visualization-000003.png"));
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  ASSERT_TRUE(decode_png(png.body, &width, &height, &rgb));
  EXPECT_EQ(height, 64);
  std::set<uint32_t> colours;
  for (size_t i = 0; i + 2 < rgb.size(); i += 3)
    colours.insert(rgb[i] << 16 | rgb[i + 1] << 8 | rgb[i + 2]);
  EXPECT_GE(colours.size(), 3u) << "the picture is blank";
  // Only pictures of the run's sources, by plain name.
  EXPECT_EQ(
      call(api, "GET", "/api/picture", Json(), "source=1&file=visualization-000003.png").status,
      404);
  EXPECT_EQ(call(api, "GET", "/api/picture", Json(), "source=0&file=../vis.yaml").status, 404);
  EXPECT_EQ(call(api, "GET", "/api/picture", Json(), "source=x").status, 400);
}

TEST(GrlcApi, RefusesToRunAnInvalidConfiguration) {
  const std::string dir = temp_dir("grlc_invalid");
  grlc::Api api(dir + "/bad.yaml", binary_path("grld"), dir);
  Json body = Json::object();
  body["config"] = short_config("22");
  body["config"]["experiment"]["agent"]["predictor"]["gamma"] = "2";
  const Json r = Json::parse(call(api, "POST", "/api/run", body).body);
  EXPECT_FALSE(r.at("started").as_bool());
  EXPECT_EQ(r.at("error").at("path").str(), "experiment/agent/predictor/gamma");
  EXPECT_FALSE(fs::exists(dir + "/bad.yaml"));
}

TEST(GrlcApi, StopsARunningExperiment) {
  const std::string dir = temp_dir("grlc_stop");
  grlc::Api api(dir + "/long.yaml", binary_path("grld"), dir);
  Json body = Json::object();
  body["config"] = short_config("0");  // no trial limit: runs until stopped
  ASSERT_TRUE(Json::parse(call(api, "POST", "/api/run", body).body).at("started").as_bool());
  // Wait for the first reported episode, so grld has installed its interrupt handler.
  for (int i = 0; i < 600 && api.runner().status(0).at("count").as_number() < 1; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(api.runner().running());
  EXPECT_TRUE(Json::parse(call(api, "POST", "/api/stop", Json::object()).body).at("ok").as_bool());
  api.runner().wait();
  const Json status = api.runner().status(0);
  EXPECT_EQ(status.at("state").str(), "stopped");
  EXPECT_EQ(status.at("exit_code").as_number(), 130) << status.at("stderr").str();
  // A second run can start once the first has ended.
  body["config"] = short_config("11");
  ASSERT_TRUE(Json::parse(call(api, "POST", "/api/run", body).body).at("started").as_bool());
  api.runner().wait();
  EXPECT_EQ(api.runner().status(0).at("state").str(), "finished");
}

}  // namespace
}  // namespace grl::testing
