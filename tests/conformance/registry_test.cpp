// The conformance suite: one case per registered type. Each type is built from a minimal valid
// configuration generated from its declared parameters (required objects are filled with a
// companion of the requested kind, defaults are left to the declaration), or from a hand-written
// fixture where it needs specific companions. Then:
//   - the built configuration is written back as YAML, rebuilt, and must dump identically;
//   - `reset` is sent to the whole tree;
//   - environments, agents, policies, projectors and representations are exercised for a few
//     steps, their outputs must be finite, and the same steps after a second reset must give the
//     same outputs (reset restores the initial state, including random streams).
// A type that cannot be built this way fails; the only exclusions are listed in kExcluded with
// the reason and the test that covers them instead.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <fstream>
#include <sstream>

#include "grl/agents/agent.h"
#include "grl/core/configurable.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/policies/policy.h"
#include "grl/projectors/projection.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

// Types that need an external process or service to be built at all. Each is covered by the
// named test, which starts what the type needs.
const std::map<std::string, std::string> kExcluded = {
    // A ROS node: needs a ROS master (roscore). tests/addons/ros/ drives it with one.
    {"communicator/ros", "tests/addons/ros (needs roscore)"},
    // Connects to an environment served by another grld at configure time.
    // RpcEnvironment.* in tests/addons/rpc_test.cpp starts that server.
    {"environment/rpc", "tests/addons/rpc_test.cpp (needs a grld server process)"},
};

// Types that are built, dumped, rebuilt and reset here, but whose steps wait for messages from a
// peer process; ZeroMq* in tests/addons/zeromq_test.cpp runs them against one.
const std::set<std::string> kBuildOnly = {"agent/communicator", "environment/communicator",
                                          "representation/communicator"};

// Shared objects that companions refer to: the pendulum swing-up, a discretizer of its action,
// tile-coding projectors of observations (2-D) and observation-action pairs (3-D), linear
// representations on them and a greedy Q policy.
const char* kContext = R"(env:
  type: environment/modeled
  model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
  task: {type: task/pendulum/swingup}
disc: {type: discretizer/uniform, min: env/task/action_min, max: env/task/action_max, steps: [3]}
po: {type: projector/tile_coding, tilings: 4, memory: 4096, resolution: [0.5, 5]}
pp: {type: projector/tile_coding, tilings: 4, memory: 4096, resolution: [0.5, 5, 3]}
rq: {type: representation/parameterized/linear, memory: 4096, outputs: 1}
rv: {type: representation/parameterized/linear, memory: 4096, outputs: 1}
ra: {type: representation/parameterized/linear, memory: 4096, outputs: 1, init_min: [0], init_max: [0]}
q:
  type: mapping/policy/value/q
  discretizer: disc
  projector: pp
  representation: rq
  sampler: {type: sampler/greedy}
om: {type: observation_model/fixed, model: env/model, task: env/task}
sf: {type: mapping/policy/parameterized/state_feedback, operating_state: [0, 0], operating_action: [0], gains: [0, 0]}
)";

// Companions by requested type string (longest prefix of "base.role" wins).
const std::vector<std::pair<std::string, std::string>> kCompanions = {
    {"environment", "env"},
    {"model", "env/model"},
    {"dynamics", "env/model/dynamics"},
    {"task", "env/task"},
    {"discretizer", "disc"},
    {"projector", "po"},
    {"projector.pair", "pp"},
    {"representation", "rv"},
    {"representation.value/action", "rq"},
    {"representation.action", "ra"},
    {"representation/parameterized.action", "ra"},
    {"trace", "{type: trace/enumerated/replacing}"},
    {"sampler", "{type: sampler/greedy}"},
    {"mapping", "q"},
    {"mapping/policy", "q"},
    {"mapping/policy/value", "q"},
    {"agent", "{type: agent/fixed, policy: q}"},
    {"predictor", "{type: predictor/sarsa, projector: pp, representation: rq, trace: {type: "
                  "trace/enumerated/replacing}}"},
    {"communicator", "{type: communicator/zeromq/request_reply, role: ZMQ_REP, addr: "
                     "'tcp://127.0.0.1:5593', timeout: 1}"},
    {"signal/vector", "{type: signal/vector}"},
    {"signal/matrix", "{type: signal/matrix}"},
    {"projector/sample", "{type: projector/sample/ann, inputs: 2}"},
    {"random_generator", "{type: random_generator/uniform}"},
    {"observation_model", "om"},
    {"mapping/puddle", "{type: mapping/puddle}"},
    {"agent/sub", "{type: agent/sub/voluntary, agent: {type: agent/fixed, policy: q}}"},
    // Two parameters: CMA-ES over a 4096-weight linear policy would spend seconds per step.
    {"optimizer", "{type: optimizer/cma, policy: sf}"},
    {"mapping/policy/parameterized", "sf"},
    {"solver", "{type: solver/lqr, operating_state: [0, 0], operating_action: [0], model: om, "
               "policy: sf}"},
    {"mapping/policy/parameterized/state_feedback", "sf"},
    {"sandbox_model", "{type: sandbox_model/compass_walker}"},
    {"predictor/full", "{type: predictor/full/qi, model: om, discretizer: disc, projector: pp, "
                       "representation: rq}"},
    {"experiment", "{type: experiment/online_learning, trials: 1, environment: env, agent: "
                   "{type: agent/fixed, policy: q}}"},
};

// Optional parameters that are filled anyway, because the defaults of other parameters need them
// (a predictor's default lambda needs a trace).
const std::set<std::string> kFillOptional = {"trace"};

// Hand-written configurations of `obj` for types whose companions must fit together in a way the
// generic companions do not (written after the context).
// `@DIR@` is replaced by a scratch directory holding `timeline.csv` (time, value).
const std::map<std::string, std::string> kFixtures = {
    {"discretizer/peaked", "obj: {type: discretizer/peaked, steps: [5], peaking: [2]}\n"},
    {"discretizer/uniform", "obj: {type: discretizer/uniform, steps: [5]}\n"},
    {"dynamics/mountain", "obj: {type: dynamics/mountain, map: {type: mapping/puddle}}\n"},
    {"environment/sandbox", R"(obj:
  type: environment/sandbox
  model: {type: sandbox_model/compass_walker}
  task: {type: task/compass_walker/walk}
)"},
    {"exporter/csv", "obj: {type: exporter/csv, file: @DIR@/export}\n"},
    {"importer/csv", "obj: {type: importer/csv, file: @DIR@/timeline}\n"},
    {"mapping/timeline", "obj: {type: mapping/timeline, importer: {type: importer/csv, file: "
                         "@DIR@/timeline}}\n"},
    {"mapping/policy/feed_forward", "obj: {type: mapping/policy/feed_forward, controls: {type: "
                                    "mapping/timeline, importer: {type: importer/csv, file: "
                                    "@DIR@/timeline}}}\n"},
    {"mapping/policy/parameterized/pid",
     "obj: {type: mapping/policy/parameterized/pid, setpoint: [0, 0], p: [1, 0.1]}\n"},
    {"mapping/policy/parameterized/pidt",
     "obj: {type: mapping/policy/parameterized/pidt, inputs: 2, p: [1, 0.1], trajectory: {type: "
     "mapping/timeline, importer: {type: importer/csv, file: @DIR@/timeline2}}}\n"},
    {"mapping/policy/parameterized/state_feedback",
     "obj: {type: mapping/policy/parameterized/state_feedback, operating_state: [0, 0], "
     "operating_action: [0], gains: [1, 0.1]}\n"},
    {"mapping/policy/value/q/bounded",
     "obj: {type: mapping/policy/value/q/bounded, bound: [1], discretizer: disc, projector: pp, "
     "representation: rq, sampler: {type: sampler/greedy}}\n"},
    {"model/puddle", "obj: {type: model/puddle, map: {type: mapping/puddle}}\n"},
    {"task/puddle/regulator", "obj: {type: task/puddle/regulator, map: {type: mapping/puddle}}\n"},
    // The transition model predicts next state, reward and terminal: |S| + 2 = 4 outputs.
    {"observation_model/approximated", R"(rt: {type: representation/parameterized/linear, memory: 4096, outputs: 4}
obj: {type: observation_model/approximated, projector: pp, representation: rt}
)"},
    {"observation_model/fixed_reward", R"(rt: {type: representation/parameterized/linear, memory: 4096, outputs: 4}
obj: {type: observation_model/fixed_reward, projector: pp, representation: rt, task: env/task}
)"},
    {"predictor/model", R"(rt: {type: representation/parameterized/linear, memory: 4096, outputs: 4}
obj: {type: predictor/model, projector: pp, representation: rt}
)"},
    {"predictor/ggq", R"(r2: {type: representation/parameterized/linear, memory: 4096, outputs: 2}
obj: {type: predictor/ggq, projector: pp, representation: r2, policy: q}
)"},
    {"agent/master/sequential", R"(p2: {type: projector/tile_coding, tilings: 4, memory: 4096, resolution: [0.5, 5, 3, 3]}
obj:
  type: agent/master/sequential
  agent1: {type: agent/fixed, policy: q}
  agent2:
    type: agent/fixed
    policy: {type: mapping/policy/value/q, discretizer: disc, projector: p2, representation: rq, sampler: {type: sampler/greedy}}
)"},
    {"agent/master/sequential/additive", R"(p2: {type: projector/tile_coding, tilings: 4, memory: 4096, resolution: [0.5, 5, 3, 3]}
obj:
  type: agent/master/sequential/additive
  agent1: {type: agent/fixed, policy: q}
  agent2:
    type: agent/fixed
    policy: {type: mapping/policy/value/q, discretizer: disc, projector: p2, representation: rq, sampler: {type: sampler/greedy}}
)"},
    {"projector/grid/index", R"(od: {type: discretizer/uniform, min: env/task/observation_min, max: env/task/observation_max, steps: [5, 5]}
obj: {type: projector/grid/index, discretizer: od}
)"},
    {"projector/grid/position", R"(od: {type: discretizer/uniform, min: env/task/observation_min, max: env/task/observation_max, steps: [5, 5]}
obj: {type: projector/grid/position, discretizer: od}
)"},
    {"projector/monomial", "obj: {type: projector/monomial, operating_input: [0, 0], degree: 2}\n"},
    {"projector/pre/peaked", "obj: {type: projector/pre/peaked, peaking: [2, 2], projector: po}\n"},
    {"projector/pre/scaling", "obj: {type: projector/pre/scaling, scaling: [1, 0.5], projector: po}\n"},
    {"projector/rbf", "obj: {type: projector/rbf, steps: [5, 5]}\n"},
    {"projector/rbf/gauss", "obj: {type: projector/rbf/gauss, steps: [5, 5]}\n"},
    {"projector/tile_coding", "obj: {type: projector/tile_coding, resolution: [0.5, 5], memory: 4096}\n"},
    {"projector/split", R"(sd: {type: discretizer/uniform, min: [-3], max: [3], steps: [3]}
obj: {type: projector/split, index: [0, 1], discretizer: sd, projector: {type: projector/tile_coding, tilings: 4, memory: 1024, resolution: [0.5]}}
)"},
    {"representation/llr", R"(xp: {type: projector/sample/ann, inputs: 2}
obj: {type: representation/llr, projector: xp}
)"},
    {"representation/parameterized/ann", R"(obj: {type: representation/parameterized/ann, inputs: 2}
xp: {type: projector/identity}
)"},
    // A fixed number of search iterations: the default time budget is not reproducible.
    {"mapping/policy/mcts",
     "obj: {type: mapping/policy/mcts, model: om, discretizer: disc, horizon: 10, iterations: 20}\n"},
    {"mapping/policy/uct",
     "obj: {type: mapping/policy/uct, model: om, discretizer: disc, horizon: 10, iterations: 20}\n"},
    {"sampler/pada", "obj: {type: sampler/pada, discretizer: disc, delta: [1]}\n"},
    {"sampler/epsilon_pada", "obj: {type: sampler/epsilon_pada, discretizer: disc, delta: [1]}\n"},
    {"sampler/pada_ornstein_ohlenbeck",
     "obj: {type: sampler/pada_ornstein_ohlenbeck, discretizer: disc, pada: {type: sampler/pada, "
     "discretizer: disc, delta: [1]}}\n"},
    {"solver/lqr", "obj: {type: solver/lqr, operating_state: [0, 0], operating_action: [0], model: "
                   "om, policy: sf}\n"},
    {"solver/vi", R"(od: {type: discretizer/uniform, min: env/task/observation_min, max: env/task/observation_max, steps: [5, 5]}
obj:
  type: solver/vi
  discretizer: od
  predictor: {type: predictor/full/vi, model: om, discretizer: disc, projector: po, representation: rv}
)"},
    {"solver/ilqg", R"(obj:
  type: solver/ilqg
  horizon: 5
  iterations: 2
  model: om
  policy: {type: mapping/policy/sample_feedback}
)"},
    {"agent/sub/filtering", "obj: {type: agent/sub/filtering, agent: {type: agent/sub/voluntary, "
                            "agent: {type: agent/fixed, policy: q}}}\n"},
};

// The object under test is always at `obj`.
std::string companion_for(const ParamSpec& ps) {
  const std::string want = ps.type_string();
  size_t best = 0;
  std::string found;
  for (const auto& [prefix, yaml] : kCompanions) {
    if (want.rfind(prefix, 0) == 0 && prefix.size() > best &&
        (want.size() == prefix.size() || want[prefix.size()] == '.' ||
         want[prefix.size()] == '/')) {
      best = prefix.size();
      found = yaml;
    }
  }
  return found;
}

// A directory with the CSV files the importer fixtures read: rows of time and value(s).
const std::string& scratch_dir() {
  static const std::string dir = [] {
    const std::string d = temp_dir("conformance");
    std::ofstream(d + "/timeline.csv") << "0, 0.5\n0.5, -0.5\n1, 0\n";
    std::ofstream(d + "/timeline2.csv") << "0, 0, 0\n0.5, 0.1, 0\n1, 0, 0\n";
    return d;
  }();
  return dir;
}

struct Case {
  std::string type;
  std::string yaml;
  std::string problem;  // why no configuration could be generated
};

Case make_case(const TypeInfo& info) {
  Case c{info.name, "", ""};
  auto fixture = kFixtures.find(info.name);
  if (fixture != kFixtures.end()) {
    c.yaml = std::string(kContext) + fixture->second;
    for (size_t at; (at = c.yaml.find("@DIR@")) != std::string::npos;)
      c.yaml.replace(at, 5, scratch_dir());
    return c;
  }
  std::ostringstream os;
  os << kContext;
  // Visualizations draw through a visualizer, which must be defined before them.
  if (info.name.rfind("visualization/", 0) == 0)
    os << "vis: {type: visualizer/file, output: " << scratch_dir() << "/vis, interval: 0}\n";
  os << "obj:\n  type: " << info.name << "\n";
  for (const ParamSpec& ps : info.request()) {
    if (ps.provided()) continue;
    if (ps.optional && !(ps.is_object() && kFillOptional.count(ps.base))) continue;
    if (ps.is_object()) {
      const std::string companion = companion_for(ps);
      if (companion.empty()) {
        c.problem = "no companion for required parameter '" + ps.name + "' (" + ps.type_string() +
                    "): add one to kCompanions or a fixture to kFixtures";
        return c;
      }
      os << "  " << ps.name << ": " << (ps.kind == ParamKind::kObjectList ? "[" : "") << companion
         << (ps.kind == ParamKind::kObjectList ? "]" : "") << "\n";
    } else if (ps.kind == ParamKind::kString && !ps.options.empty()) {
      os << "  " << ps.name << ": " << ps.options.front() << "\n";
    } else if (ps.kind == ParamKind::kString) {
      c.problem = "required string parameter '" + ps.name + "' needs a fixture in kFixtures";
      return c;
    }
  }
  c.yaml = os.str();
  return c;
}

std::vector<std::string> conformance_types() {
  std::vector<std::string> out;
  for (const TypeInfo* t : Registry::instance().types()) {
    if (t->name.find("test") != std::string::npos) continue;  // test-only types, by rule
    out.push_back(t->name);
  }
  return out;
}

bool finite(const Vector& v) { return v.allFinite(); }

void reset_all(ConfigTree* tree) {
  for (const std::string& key : tree->top_level_keys()) {
    if (Configurable* c = tree->find(key)) c->reset(0);
  }
}

// The action dimension of an environment: its task's provided action_dims, wherever it sits.
Vector zero_action(const ConfigTree& tree, const std::string& env) {
  for (const char* sub : {"/task", "/environment/task", "/environment/environment/task",
                                 "/environment/task/task", "/model/task", "/sandbox/task"}) {
    if (const Value* v = tree.value(env + sub + "/action_dims")) {
      if (auto* n = std::get_if<int64_t>(v)) return Vector::Zero(*n);
    }
    if (const Value* v = tree.value(env + sub + "/action_min")) {
      if (auto* x = std::get_if<Vector>(v)) return Vector::Zero(x->size());
    }
  }
  return Vector::Zero(1);
}

// Runs a few steps of whatever the object is, appending every output to `trace`.
void exercise(ConfigTree* tree, Configurable* obj, std::vector<double>* trace) {
  auto record = [&](const Vector& v, const std::string& what) {
    ASSERT_TRUE(finite(v)) << what << " is not finite: " << v.transpose();
    for (Eigen::Index i = 0; i < v.size(); ++i) trace->push_back(v[i]);
  };
  auto* ctx_env = tree->get<Environment>("env");
  ASSERT_NE(ctx_env, nullptr);
  Observation obs;
  double reward = 0;
  int terminal = 0;

  if (auto* env = dynamic_cast<Environment*>(obj)) {
    const Vector a = zero_action(*tree, "obj");
    env->start(0, &obs);
    record(obs.v, "first observation");
    for (int i = 0; i < 5 && terminal == 0; ++i) {
      const double tau = env->step(a, &obs, &reward, &terminal);
      record(obs.v, "observation");
      ASSERT_TRUE(std::isfinite(reward) && std::isfinite(tau)) << reward << " " << tau;
      trace->push_back(reward);
    }
    return;
  }
  ctx_env->start(0, &obs);
  const Vector action0 = zero_action(*tree, "env");
  if (auto* agent = dynamic_cast<Agent*>(obj)) {
    Action a;
    agent->start(obs, &a);
    record(a.v, "first action");
    for (int i = 0; i < 5; ++i) {
      const double tau = ctx_env->step(a.v.size() == action0.size() ? a.v : action0, &obs, &reward,
                                       &terminal);
      if (i == 4 || terminal != 0) {
        agent->end(tau, obs, reward);
        break;
      }
      agent->step(tau, obs, reward, &a);
      record(a.v, "action");
    }
    return;
  }
  if (auto* policy = dynamic_cast<Policy*>(obj)) {
    Action a;
    for (int i = 0; i < 5 && terminal == 0; ++i) {
      policy->act(0.03 * i, obs, &a);
      record(a.v, "action");
      ctx_env->step(a.v.size() == action0.size() ? a.v : action0, &obs, &reward, &terminal);
    }
    return;
  }
  auto project = [&](const Projector& p, Projection* out) {
    // Observation projectors take the 2-D pendulum state, pair projectors state and action.
    try {
      p.project(obs.v, out);
    } catch (const ConfigError&) {
      Vector pair(obs.v.size() + 1);
      pair << obs.v, 0.0;
      p.project(pair, out);
    }
  };
  auto record_projection = [&](const Projection& p, size_t memory) {
    if (p.kind == Projection::Kind::kDense) {
      record(p.dense, "dense projection");
      return;
    }
    for (int64_t i : p.indices) {
      ASSERT_GE(i, 0);
      if (memory > 0) {
        ASSERT_LT(static_cast<size_t>(i), memory);
      }
      trace->push_back(static_cast<double>(i));
    }
    for (double w : p.weights) {
      ASSERT_TRUE(std::isfinite(w));
      trace->push_back(w);
    }
  };
  if (auto* projector = dynamic_cast<Projector*>(obj)) {
    Projection p;
    for (int i = 0; i < 3; ++i) {
      project(*projector, &p);
      record_projection(p, projector->memory());
      ctx_env->step(action0, &obs, &reward, &terminal);
    }
    return;
  }
  if (auto* rep = dynamic_cast<Representation*>(obj)) {
    // The representation reads projections of the fixture's `xp` (default: the 3-D tile coding).
    const std::string with = tree->find("xp") ? "xp" : "pp";
    auto* projector = tree->get<Projector>(with);
    ASSERT_NE(projector, nullptr) << with;
    Projection p;
    Vector out;
    for (int i = 0; i < 3; ++i) {
      project(*projector, &p);
      rep->read(p, &out);
      record(out, "representation output");
      rep->update(p, Vector::Constant(static_cast<Eigen::Index>(rep->outputs()), 0.1));
      rep->finalize();
      rep->read(p, &out);
      record(out, "representation output after update");
      ctx_env->step(action0, &obs, &reward, &terminal);
    }
  }
}

class Conformance : public ::testing::TestWithParam<std::string> {};

TEST_P(Conformance, BuildsDumpsIdenticallyResetsAndRunsFinite) {
  const TypeInfo& info = Registry::instance().resolve(GetParam());
  if (kExcluded.count(info.name)) GTEST_SKIP() << "covered by " << kExcluded.at(info.name);
  // A window needs an X display; Visualizer.GlutWindowUnderXvfbShowsThePendulum starts Xvfb.
  if (info.name == "visualizer/glut" && std::getenv("DISPLAY") == nullptr)
    GTEST_SKIP() << "no X display; covered by Visualizer.GlutWindowUnderXvfbShowsThePendulum";
  const Case c = make_case(info);
  ASSERT_TRUE(c.problem.empty()) << c.problem;
  SCOPED_TRACE(c.yaml);

  std::string dumped;
  {
    ConfigTree tree;
    tree.load_string(c.yaml, "conformance.yaml");
    ASSERT_NO_THROW(tree.instantiate());
    Configurable* obj = tree.find("obj");
    ASSERT_NE(obj, nullptr);
    EXPECT_EQ(obj->type_name(), info.name);
    dumped = tree.dump();

    // reset, then a few steps twice, each after a reset: finite and identical.
    std::vector<double> first, second;
    ASSERT_NO_THROW(reset_all(&tree));
    if (kBuildOnly.count(info.name) == 0) {
      ASSERT_NO_FATAL_FAILURE(exercise(&tree, obj, &first));
    }
    ASSERT_NO_THROW(reset_all(&tree));
    if (kBuildOnly.count(info.name) == 0) {
      ASSERT_NO_FATAL_FAILURE(exercise(&tree, obj, &second));
    }
    EXPECT_EQ(first, second) << "the steps after a reset differ from the first ones";
  }
  // Written back and rebuilt (after the first tree is gone, so that resources such as sockets are
  // free again): the same objects, the same dump.
  ConfigTree again;
  again.load_string(dumped, "dumped.yaml");
  ASSERT_NO_THROW(again.instantiate()) << dumped;
  EXPECT_EQ(again.dump(), dumped);
  ASSERT_NE(again.find("obj"), nullptr);
  EXPECT_EQ(again.find("obj")->type_name(), info.name);
}

INSTANTIATE_TEST_SUITE_P(Registry, Conformance, ::testing::ValuesIn(conformance_types()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// The tables stay honest: fixtures and exclusions name registered types (add-on types only when
// their add-on is built), and the exclusion table stays tiny.
TEST(ConformanceTables, NameRegisteredTypesAndExcludeLittle) {
  for (const auto& [type, yaml] : kFixtures) {
    EXPECT_TRUE(Registry::instance().find(type) != nullptr) << "stale fixture: " << type;
    EXPECT_EQ(kExcluded.count(type), 0u) << type << " has a fixture and an exclusion";
  }
  for (const auto& [type, yaml] : kCompanions) {
    // References to the context, or inline objects of a registered type.
    const size_t at = yaml.find("type: ");
    if (at == std::string::npos) continue;
    const std::string name = yaml.substr(at + 6, yaml.find_first_of(",}", at) - at - 6);
    EXPECT_TRUE(Registry::instance().find(name) != nullptr) << "stale companion: " << name;
  }
  EXPECT_LE(kExcluded.size() + kBuildOnly.size(), 6u) << "keep the exclusion tables tiny";
}

}  // namespace
}  // namespace grl::testing
