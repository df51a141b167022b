// task/lua: a task written in Lua 5.4 (docs/lua.md). The file defines the functions start,
// observe, evaluate (required), invert and actuate (optional), and the globals observation_min,
// observation_max, action_min, action_max, reward_min and reward_max (optionally also
// observation_dims and action_dims, which must then agree). `options` is Lua code run before the
// file, e.g. "timeout = 4.99". Randomness comes from the task's own stream (grl.uniform,
// grl.normal, math.random), so runs are reproducible.
#include <filesystem>
#include <lua.hpp>
#include <string>

#include "grl/environments/environment.h"

#ifndef GRL_LUA_SOURCE_DIR
#define GRL_LUA_SOURCE_DIR "."
#endif

namespace grl {
namespace {

namespace fs = std::filesystem;

// The task's random stream, stored as an upvalue of the Lua functions below.
Rng* stream(lua_State* L) { return static_cast<Rng*>(lua_touserdata(L, lua_upvalueindex(1))); }

int lua_uniform(lua_State* L) {
  Rng* rng = stream(L);
  if (lua_gettop(L) >= 2) {
    lua_pushnumber(L, rng->uniform(luaL_checknumber(L, 1), luaL_checknumber(L, 2)));
  } else {
    lua_pushnumber(L, rng->uniform());
  }
  return 1;
}

int lua_normal(lua_State* L) {
  lua_pushnumber(L, stream(L)->normal(luaL_optnumber(L, 1, 0), luaL_optnumber(L, 2, 1)));
  return 1;
}

// math.random with Lua's semantics: () -> [0, 1), (m) -> integer in [1, m], (m, n) -> [m, n].
int lua_random(lua_State* L) {
  Rng* rng = stream(L);
  const int n = lua_gettop(L);
  if (n == 0) {
    lua_pushnumber(L, rng->uniform());
    return 1;
  }
  lua_Integer lo = 1, hi;
  if (n == 1) {
    hi = luaL_checkinteger(L, 1);
  } else {
    lo = luaL_checkinteger(L, 1);
    hi = luaL_checkinteger(L, 2);
  }
  luaL_argcheck(L, lo <= hi, n, "interval is empty");
  const uint64_t span = static_cast<uint64_t>(hi) - static_cast<uint64_t>(lo) + 1;
  lua_pushinteger(L, static_cast<lua_Integer>(static_cast<uint64_t>(lo) + rng->integer(span)));
  return 1;
}

int lua_randomseed(lua_State*) { return 0; }  // the stream is seeded by GRL

class LuaTask : public Task {
 public:
  ~LuaTask() override {
    if (L_) lua_close(L_);
  }

  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Str("file", "Lua task file", "cfg/lua/pendulum_swingup.lua"));
    config->push_back(CRP::Str("options", "Lua string to execute when loading task", ""));
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    file_ = find_file(config.get<std::string>("file"));
    if (L_) lua_close(L_);
    L_ = luaL_newstate();
    if (!L_) throw ConfigError("cannot create a Lua state (out of memory)", path());
    luaL_openlibs(L_);
    install_library();
    const std::string options = config.get<std::string>("options");
    if (!options.empty()) {
      if (luaL_loadbufferx(L_, options.data(), options.size(), "=options", "t") != LUA_OK ||
          lua_pcall(L_, 0, 0, 0) != LUA_OK)
        throw ConfigError("Lua error in options: " + pop_message(), path());
    }
    if (luaL_loadfilex(L_, file_.c_str(), "t") != LUA_OK || lua_pcall(L_, 0, 0, 0) != LUA_OK)
      throw ConfigError("Lua error: " + pop_message(), path());

    start_ = function("start", true);
    observe_ = function("observe", true);
    evaluate_ = function("evaluate", true);
    invert_ = function("invert", false);
    actuate_ = function("actuate", false);

    const Vector omin = global_vector("observation_min"), omax = global_vector("observation_max");
    const Vector amin = global_vector("action_min"), amax = global_vector("action_max");
    if (omin.size() != omax.size())
      throw ConfigError("observation_min has " + std::to_string(omin.size()) +
                            " elements but observation_max has " + std::to_string(omax.size()),
                        path());
    if (amin.size() != amax.size())
      throw ConfigError("action_min has " + std::to_string(amin.size()) +
                            " elements but action_max has " + std::to_string(amax.size()),
                        path());
    check_dims("observation_dims", omin.size());
    check_dims("action_dims", amin.size());
    observation_dims_ = omin.size();
    action_dims_ = amin.size();
    provide(config, omin, omax, amin, amax, global_number("reward_min"),
            global_number("reward_max"));
  }

  void start(int test, Vector* state) override {
    push(start_);
    lua_pushinteger(L_, test);
    call(start_, 1, 1);
    to_vector(-1, start_, "its result", -1, state);
    lua_pop(L_, 1);
  }

  void observe(const Vector& state, Observation* obs, int* terminal) const override {
    push(observe_);
    push_vector(state);
    call(observe_, 1, 2);
    to_vector(-2, observe_, "its first result (the observation)", observation_dims_, &obs->v);
    int t = 0;
    if (!lua_isnil(L_, -1)) {
      int isnum = 0;
      const lua_Integer v = lua_tointegerx(L_, -1, &isnum);
      if (lua_isboolean(L_, -1)) {
        t = lua_toboolean(L_, -1) ? kAbsorbing : kContinue;
      } else if (!isnum || v < 0 || v > 2) {
        lua_pop(L_, 2);
        throw shape_error(observe_, "its second result (terminal) must be 0, 1 or 2");
      } else {
        t = static_cast<int>(v);
      }
    }
    lua_pop(L_, 2);
    *terminal = t;
    obs->absorbing = t == kAbsorbing;
  }

  void evaluate(const Vector& state, const Vector& action, const Vector& next,
                double* reward) const override {
    push(evaluate_);
    push_vector(state);
    push_vector(action);
    push_vector(next);
    call(evaluate_, 3, 1);
    int isnum = 0;
    const double r = lua_tonumberx(L_, -1, &isnum);
    lua_pop(L_, 1);
    if (!isnum) throw shape_error(evaluate_, "it must return the reward (a number)");
    *reward = r;
  }

  bool actuate(const Vector& prev, const Vector& state, const Vector& action,
               Vector* actuation) const override {
    if (actuate_.ref == LUA_NOREF) {
      *actuation = action;
      return true;
    }
    push(actuate_);
    push_vector(state);
    push_vector(action);
    call(actuate_, 2, 1);
    to_vector(-1, actuate_, "its result (the actuation)", -1, actuation);
    lua_pop(L_, 1);
    return true;
  }

  bool invert(const Observation& obs, Vector* state, double time) const override {
    if (invert_.ref == LUA_NOREF) return false;
    push(invert_);
    push_vector(obs.v);
    lua_pushnumber(L_, time);
    call(invert_, 2, 1);
    to_vector(-1, invert_, "its result (the state)", -1, state);
    lua_pop(L_, 1);
    return true;
  }

 private:
  struct Function {
    std::string name;
    int ref = LUA_NOREF;
    int line = 0;  // where it is defined
  };

  std::string find_file(const std::string& name) const {
    if (name.empty()) throw ConfigError("expected a Lua task file, found none", path());
    for (const fs::path& p : {fs::path(name), fs::path(GRL_LUA_SOURCE_DIR) / name})
      if (fs::is_regular_file(p)) return p.string();
    throw ConfigError("Lua task file '" + name + "' not found", path());
  }

  void install_library() {
    Rng* rng = &this->rng();
    const luaL_Reg grl_functions[] = {
        {"uniform", lua_uniform}, {"normal", lua_normal}, {nullptr, nullptr}};
    lua_newtable(L_);
    lua_pushlightuserdata(L_, rng);
    luaL_setfuncs(L_, grl_functions, 1);
    lua_setglobal(L_, "grl");
    lua_getglobal(L_, "math");
    const luaL_Reg math_functions[] = {
        {"random", lua_random}, {"randomseed", lua_randomseed}, {nullptr, nullptr}};
    lua_pushlightuserdata(L_, rng);
    luaL_setfuncs(L_, math_functions, 1);
    lua_pop(L_, 1);
  }

  std::string pop_message() {
    std::string m = lua_isstring(L_, -1) ? lua_tostring(L_, -1) : "(error object is not a string)";
    lua_pop(L_, 1);
    return m;
  }

  Function function(const char* name, bool required) {
    Function f;
    f.name = name;
    lua_getglobal(L_, name);
    if (lua_isfunction(L_, -1)) {
      lua_Debug ar;
      lua_pushvalue(L_, -1);
      lua_getinfo(L_, ">S", &ar);
      f.line = ar.linedefined;
      f.ref = luaL_ref(L_, LUA_REGISTRYINDEX);
      return f;
    }
    const bool present = !lua_isnil(L_, -1);
    const std::string type = luaL_typename(L_, -1);
    lua_pop(L_, 1);
    if (present)
      throw ConfigError(file_ + ": expected '" + name + "' to be a function, found a " + type,
                        path());
    if (required)
      throw ConfigError(file_ + ": the Lua task does not define the function '" +
                            std::string(name) + "' (required: start, observe, evaluate)",
                        path());
    return f;
  }

  Vector global_vector(const char* name) {
    lua_getglobal(L_, name);
    if (!lua_istable(L_, -1)) {
      const std::string type = luaL_typename(L_, -1);
      lua_pop(L_, 1);
      throw ConfigError(file_ + ": expected the global '" + std::string(name) +
                            "' to be a table of numbers, found " + type,
                        path());
    }
    Vector v;
    std::string bad;
    if (!read_vector(-1, &v, &bad)) {
      lua_pop(L_, 1);
      throw ConfigError(file_ + ": " + name + ": " + bad, path());
    }
    lua_pop(L_, 1);
    return v;
  }

  double global_number(const char* name) {
    lua_getglobal(L_, name);
    int isnum = 0;
    const double v = lua_tonumberx(L_, -1, &isnum);
    const std::string type = luaL_typename(L_, -1);
    lua_pop(L_, 1);
    if (!isnum)
      throw ConfigError(
          file_ + ": expected the global '" + std::string(name) + "' to be a number, found " + type,
          path());
    return v;
  }

  void check_dims(const char* name, Eigen::Index size) {
    lua_getglobal(L_, name);
    const bool present = !lua_isnil(L_, -1);
    lua_pop(L_, 1);
    if (!present) return;
    const double d = global_number(name);
    if (d != static_cast<double>(size))
      throw ConfigError(file_ + ": " + name + " is " + std::to_string(static_cast<long>(d)) +
                            " but the ranges have " + std::to_string(size) + " elements",
                        path());
  }

  // Reads the table at `index` as a sequence of numbers.
  bool read_vector(int index, Vector* out, std::string* why) const {
    if (!lua_istable(L_, index)) {
      *why = std::string("expected a table of numbers, found ") + luaL_typename(L_, index);
      return false;
    }
    const int t = lua_absindex(L_, index);
    const lua_Unsigned n = lua_rawlen(L_, t);
    out->resize(static_cast<Eigen::Index>(n));
    for (lua_Unsigned i = 1; i <= n; ++i) {
      lua_rawgeti(L_, t, static_cast<lua_Integer>(i));
      int isnum = 0;
      const double v = lua_tonumberx(L_, -1, &isnum);
      lua_pop(L_, 1);
      if (!isnum) {
        *why = "element " + std::to_string(i) + " is not a number";
        return false;
      }
      (*out)[static_cast<Eigen::Index>(i - 1)] = v;
    }
    return true;
  }

  void to_vector(int index, const Function& f, const char* what, Eigen::Index size,
                 Vector* out) const {
    std::string why;
    if (!read_vector(index, out, &why)) {
      lua_settop(L_, 0);
      throw shape_error(f, std::string(what) + ": " + why);
    }
    if (size >= 0 && out->size() != size) {
      lua_settop(L_, 0);
      throw shape_error(f, std::string(what) + " has " + std::to_string(out->size()) +
                               " elements, expected " + std::to_string(size));
    }
  }

  Error shape_error(const Function& f, const std::string& what) const {
    return Error(file_ + ":" + std::to_string(f.line) + ": " + path() + ": function '" + f.name +
                 "': " + what);
  }

  void push(const Function& f) const { lua_rawgeti(L_, LUA_REGISTRYINDEX, f.ref); }

  void push_vector(const Vector& v) const {
    lua_createtable(L_, static_cast<int>(v.size()), 0);
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      lua_pushnumber(L_, v[i]);
      lua_rawseti(L_, -2, i + 1);
    }
  }

  void call(const Function& f, int nargs, int nresults) const {
    if (lua_pcall(L_, nargs, nresults, 0) != LUA_OK) {
      std::string m =
          lua_isstring(L_, -1) ? lua_tostring(L_, -1) : "(error object is not a string)";
      lua_settop(L_, 0);
      throw Error(path() + ": Lua error in function '" + f.name + "': " + m);
    }
  }

  lua_State* L_ = nullptr;
  std::string file_;
  Function start_, observe_, evaluate_, invert_, actuate_;
  Eigen::Index observation_dims_ = 0, action_dims_ = 0;
};

GRL_REGISTER_TYPE(LuaTask, "task/lua", "User-provided task specification in LUA");

}  // namespace
}  // namespace grl
