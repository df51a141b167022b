// task/lua (addons/lua): cfg/lua/pendulum_swingup.lua against task/pendulum/swingup, the sample
// configuration, provided ranges, options, the task's random stream, and error reporting.
// Skipped when the add-on is not built.
#include <gtest/gtest.h>

#include <fstream>

#include "grl/core/configurable.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/experiments/experiment.h"
#include "support/test_util.h"

namespace grl {
namespace {

#define SKIP_WITHOUT_LUA()                                                   \
  do {                                                                       \
    if (Registry::instance().find("task/lua") == nullptr)                    \
      GTEST_SKIP() << "the lua add-on is not built (install liblua5.4-dev)"; \
  } while (0)

std::string pendulum(const std::string& task) {
  return R"(
environment:
  type: environment/modeled
  model:
    type: model/dynamical
    control_step: 0.03
    integration_steps: 5
    dynamics:
      type: dynamics/pendulum
  task:
)" + task;
}

const char* kLuaTask = R"(    type: task/lua
    file: cfg/lua/pendulum_swingup.lua
)";
const char* kNativeTask = R"(    type: task/pendulum/swingup
)";

std::string write_lua(const std::string& dir, const std::string& name, const std::string& code) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << code;
  return path;
}

std::string lua_error(const std::string& file, const std::string& options = "") {
  return testing::build_error(
      pendulum("    type: task/lua\n    file: " + file + "\n    options: \"" + options + "\"\n"));
}

Vector provided(const ConfigTree& tree, const std::string& path) {
  const Value* v = tree.value(path);
  EXPECT_NE(v, nullptr) << path;
  if (!v) return Vector();
  if (const double* d = std::get_if<double>(v)) return Vector::Constant(1, *d);
  if (const int64_t* i = std::get_if<int64_t>(v)) return Vector::Constant(1, double(*i));
  return std::get<Vector>(*v);
}

// Same random voltages (some beyond the 3 V limit) into both tasks: identical observations,
// rewards and terminal codes, bit for bit, over whole episodes.
TEST(LuaTask, PendulumSwingupMatchesTheNativeTaskExactly) {
  SKIP_WITHOUT_LUA();
  auto lua = testing::build(pendulum(kLuaTask));
  auto native = testing::build(pendulum(kNativeTask));
  Environment* a = lua->get<Environment>("environment");
  Environment* b = native->get<Environment>("environment");
  Rng rng(11);
  for (int episode = 0; episode < 3; ++episode) {
    Observation oa, ob;
    a->start(episode == 2 ? 1 : 0, &oa);
    b->start(episode == 2 ? 1 : 0, &ob);
    ASSERT_EQ(oa.v, ob.v);
    int ta = 0, tb = 0, steps = 0;
    while (ta == 0) {
      const Vector action = Vector::Constant(1, rng.uniform(-4, 4));
      double ra, rb;
      a->step(action, &oa, &ra, &ta);
      b->step(action, &ob, &rb, &tb);
      ++steps;
      ASSERT_EQ(oa.v, ob.v) << "step " << steps;
      ASSERT_EQ(ra, rb) << "step " << steps;
      ASSERT_EQ(ta, tb) << "step " << steps;
      ASSERT_EQ(oa.absorbing, ob.absorbing);
    }
    EXPECT_EQ(steps, 100);
  }
}

TEST(LuaTask, ProvidesTheRangesOfTheNativeTask) {
  SKIP_WITHOUT_LUA();
  auto lua = testing::build(pendulum(kLuaTask));
  auto native = testing::build(pendulum(kNativeTask));
  for (const char* name : {"observation_dims", "observation_min", "observation_max", "action_dims",
                           "action_min", "action_max", "reward_min", "reward_max"}) {
    const std::string p = std::string("environment/task/") + name;
    EXPECT_EQ(provided(*lua, p), provided(*native, p)) << name;
  }
}

TEST(LuaTask, InvertAndOptions) {
  SKIP_WITHOUT_LUA();
  auto lua = testing::build(pendulum(std::string(kLuaTask) + "    options: \"timeout = 0.5\"\n"));
  Task* task = lua->get<Task>("environment/task");
  ASSERT_NE(task, nullptr);
  Observation obs;
  obs.v = Vector(2);
  obs.v << 1.0, -2.0;
  Vector state;
  ASSERT_TRUE(task->invert(obs, &state, 0.25));
  ASSERT_EQ(state.size(), 3);
  EXPECT_EQ(state[0], 1.0 - M_PI);
  EXPECT_EQ(state[1], -2.0);
  EXPECT_EQ(state[2], 0.25);
  // The option shortened the episode: 0.5 s / 0.03 s -> 17 steps.
  Environment* env = lua->get<Environment>("environment");
  env->start(0, &obs);
  int steps = 0, terminal = 0;
  double reward;
  while (terminal == 0) {
    env->step(Vector::Zero(1), &obs, &reward, &terminal);
    ++steps;
  }
  EXPECT_EQ(terminal, kTimeout);
  EXPECT_EQ(steps, 17);
}

// Randomness in Lua comes from the task's own stream: the same seed gives the same starts, a
// different seed different ones, and math.randomseed cannot change that.
TEST(LuaTask, RandomStartsComeFromTheTasksStream) {
  SKIP_WITHOUT_LUA();
  auto starts = [](uint64_t seed) {
    auto tree =
        testing::build(pendulum(std::string(kLuaTask) +
                                "    options: \"randomization = 1; math.randomseed(42)\"\n"),
                       seed);
    Task* task = tree->get<Task>("environment/task");
    std::vector<double> out;
    Vector s;
    for (int i = 0; i < 4; ++i) {
      task->start(0, &s);
      out.push_back(s[0]);
      EXPECT_GE(s[0], M_PI);
      EXPECT_LT(s[0], 3 * M_PI);
    }
    task->start(1, &s);  // test episodes are not randomised
    EXPECT_EQ(s[0], M_PI);
    return out;
  };
  EXPECT_EQ(starts(5), starts(5));
  EXPECT_NE(starts(5), starts(6));
}

// The sample configuration gives the same learning curve as the native task (a few trials).
TEST(LuaTask, SampleConfigurationLearnsLikeTheNativeTask) {
  SKIP_WITHOUT_LUA();
  const std::string dir = testing::temp_dir("lua_sample");
  auto curve = [&](bool use_lua) {
    ConfigTree tree;
    tree.load_file(testing::source_path("cfg/lua/pendulum_swingup.yaml"));
    tree.override_value("experiment/trials", "30");
    tree.override_value("experiment/output", dir + (use_lua ? "/lua" : "/native"));
    if (!use_lua) {
      tree.override_value("experiment/environment/task", "{type: task/pendulum/swingup}");
    }
    tree.instantiate();
    EXPECT_EQ(tree.find("experiment/environment/task")->type_name(),
              use_lua ? "task/lua" : "task/pendulum/swingup");
    return tree.get<Experiment>("experiment")->run();
  };
  const Vector lua = curve(true), native = curve(false);
  ASSERT_GT(lua.size(), 0);
  EXPECT_EQ(lua, native);
}

// --- Errors -----------------------------------------------------------------------------------

const char* kMinimal = R"(observation_min = {0}
observation_max = {1}
action_min = {-1}
action_max = {1}
reward_min = -1
reward_max = 0
function start(test) return {0, 0, 0} end
function observe(state) return {state[1]}, 0 end
function evaluate(state, action, next) return 0 end
)";

TEST(LuaTask, SyntaxErrorReportsFileAndLine) {
  SKIP_WITHOUT_LUA();
  const std::string dir = testing::temp_dir("lua_syntax");
  const std::string file =
      write_lua(dir, "syntax.lua", std::string(kMinimal) + "\nfunction broken(\n  return 1\nend\n");
  const std::string e = lua_error(file);
  EXPECT_NE(e.find("syntax.lua:12:"), std::string::npos) << e;
  EXPECT_NE(e.find("environment/task"), std::string::npos) << e;
}

TEST(LuaTask, RuntimeErrorWhileLoadingReportsFileAndLine) {
  SKIP_WITHOUT_LUA();
  const std::string dir = testing::temp_dir("lua_load_runtime");
  const std::string file =
      write_lua(dir, "load.lua", std::string(kMinimal) + "local x = nil\nlocal y = x.field\n");
  const std::string e = lua_error(file);
  EXPECT_NE(e.find("load.lua:11:"), std::string::npos) << e;
  // Errors in the options string name it.
  EXPECT_NE(lua_error(write_lua(dir, "ok.lua", kMinimal), "x = = 1").find("options:1:"),
            std::string::npos);
}

TEST(LuaTask, MissingFunctionOrRangeIsAConfigError) {
  SKIP_WITHOUT_LUA();
  const std::string dir = testing::temp_dir("lua_missing");
  std::string code = kMinimal;
  code.replace(code.find("function observe"), std::string("function observe").size(),
               "function observe_typo");
  std::string e = lua_error(write_lua(dir, "noobs.lua", code));
  EXPECT_NE(e.find("does not define the function 'observe'"), std::string::npos) << e;
  code = kMinimal;
  code.replace(code.find("action_max = {1}"), 16, "action_max = 1");
  e = lua_error(write_lua(dir, "norange.lua", code));
  EXPECT_NE(e.find("'action_max' to be a table of numbers, found number"), std::string::npos) << e;
  code = std::string(kMinimal) + "observation_dims = 2\n";
  e = lua_error(write_lua(dir, "dims.lua", code));
  EXPECT_NE(e.find("observation_dims is 2 but the ranges have 1 elements"), std::string::npos) << e;
  EXPECT_NE(lua_error(dir + "/nothere.lua").find("not found"), std::string::npos);
}

TEST(LuaTask, WrongReturnShapeIsAClearRuntimeError) {
  SKIP_WITHOUT_LUA();
  const std::string dir = testing::temp_dir("lua_shape");
  std::string code = kMinimal;
  code.replace(code.find("return {state[1]}, 0"), 20, "return {state[1], 7}, 0");
  auto tree = testing::build(
      pendulum("    type: task/lua\n    file: " + write_lua(dir, "shape.lua", code) + "\n"));
  Environment* env = tree->get<Environment>("environment");
  Observation obs;
  try {
    env->start(0, &obs);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("shape.lua:8:"), std::string::npos) << m;  // where observe is defined
    EXPECT_NE(m.find("'observe'"), std::string::npos) << m;
    EXPECT_NE(m.find("has 2 elements, expected 1"), std::string::npos) << m;
  }
  // A Lua error at run time carries the file and line of the failing statement.
  code = kMinimal;
  code.replace(code.find("return 0 end"), 12, "return next.missing.x end");
  auto tree2 = testing::build(
      pendulum("    type: task/lua\n    file: " + write_lua(dir, "run.lua", code) + "\n"));
  Environment* env2 = tree2->get<Environment>("environment");
  env2->start(0, &obs);
  double reward;
  int terminal;
  try {
    env2->step(Vector::Zero(1), &obs, &reward, &terminal);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("run.lua:9:"), std::string::npos) << m;
    EXPECT_NE(m.find("'evaluate'"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace grl
