// grl_env MEX (manual 9.1, config facts 5.1):
//   spec = grl_env(file)  or  spec = grl_env('init', file)
//   o = grl_env('start')
//   [o, r, t, d] = grl_env('step', a)    (t: 0 continue, 1 timeout, 2 absorbing; d: step time)
//   grl_env('fini')
#include <cstdio>
#include <filesystem>

#include "grl/environments/environment.h"
#include "mex_common.h"

namespace grl::mex {
namespace {

struct State {
  std::unique_ptr<ConfigTree> tree;
  Environment* env = nullptr;
  Eigen::Index action_dims = 0;
  bool started = false;
  Observation obs;
  Vector action;
};

State& state() {
  static State* s = new State();  // released in fini or at unload (mexAtExit)
  return *s;
}

void release() {
  State& s = state();
  s.env = nullptr;
  s.tree.reset();
  s.started = false;
}

void at_exit() { release(); }

const Value* spec_value(const ConfigTree& tree, const std::string& env, const std::string& name) {
  for (const std::string& p : {env + "/" + name, env + "/task/" + name}) {
    if (const Value* v = tree.value(p)) return v;
  }
  return nullptr;
}

mxArray* make_spec(const ConfigTree& tree, const std::string& env, Eigen::Index* action_dims) {
  static const char* fields[] = {"observation_dims", "observation_min", "observation_max", "action_dims",
                                 "action_min",       "action_max",      "reward_min",      "reward_max"};
  const Value* v[8];
  for (int i = 0; i < 8; ++i) {
    v[i] = spec_value(tree, env, fields[i]);
    if (v[i] == nullptr) throw UserError("Could not determine task specification.");
  }
  auto number = [](const Value* x) -> double {
    if (std::holds_alternative<int64_t>(*x)) return static_cast<double>(std::get<int64_t>(*x));
    if (std::holds_alternative<double>(*x)) return std::get<double>(*x);
    throw UserError("Could not determine task specification.");
  };
  auto vec = [](const Value* x) -> const Vector& {
    if (!std::holds_alternative<Vector>(*x)) throw UserError("Could not determine task specification.");
    return std::get<Vector>(*x);
  };
  const double od = number(v[0]), ad = number(v[3]), rmin = number(v[6]), rmax = number(v[7]);
  const Vector &omin = vec(v[1]), &omax = vec(v[2]), &amin = vec(v[4]), &amax = vec(v[5]);
  *action_dims = static_cast<Eigen::Index>(ad);
  mxArray* spec = mxCreateStructMatrix(1, 1, 8, fields);
  mxSetField(spec, 0, "observation_dims", mxCreateDoubleScalar(od));
  mxSetField(spec, 0, "observation_min", row(omin));
  mxSetField(spec, 0, "observation_max", row(omax));
  mxSetField(spec, 0, "action_dims", mxCreateDoubleScalar(ad));
  mxSetField(spec, 0, "action_min", row(amin));
  mxSetField(spec, 0, "action_max", row(amax));
  mxSetField(spec, 0, "reward_min", mxCreateDoubleScalar(rmin));
  mxSetField(spec, 0, "reward_max", mxCreateDoubleScalar(rmax));
  return spec;
}

void init(int nlhs, mxArray* plhs[], const mxArray* file_arg) {
  State& s = state();
  if (s.tree) throw UserError("Already initialized.");
  const std::string file = string_arg(file_arg);
  if (file.empty()) throw UserError("Missing configuration file name.");
  std::unique_ptr<ConfigTree> tree = load(file);
  std::string path = "environment";
  Environment* env = tree->get<Environment>(path);
  if (env == nullptr && tree->find(path) == nullptr) {
    path = "experiment/environment";
    env = tree->get<Environment>(path);
  }
  if (env == nullptr) throw UserError("Configuration file does not specify a valid environment.");
  Eigen::Index action_dims = 0;
  mxArray* spec = make_spec(*tree, path, &action_dims);
  s.tree = std::move(tree);
  s.env = env;
  s.action_dims = action_dims;
  s.started = false;
  mexLock();
  plhs[0] = spec;  // the only output; returned even with nlhs = 0 (ans)
}

void dispatch(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 1 || !mxIsChar(prhs[0])) throw UserError("Missing function name.");
  const std::string cmd = string_arg(prhs[0]);
  State& s = state();
  if (cmd == "init") {
    check_inputs(nrhs, 2);
    check_outputs(nlhs, 1);
    if (nrhs < 2) throw UserError("Missing configuration file name.");
    init(nlhs, plhs, prhs[1]);
    return;
  }
  if (cmd != "start" && cmd != "step" && cmd != "fini") {
    std::error_code ec;
    if (nrhs == 1 && (std::filesystem::exists(cmd, ec) || cmd.find('.') != std::string::npos ||
                      cmd.find('/') != std::string::npos)) {
      check_outputs(nlhs, 1);
      init(nlhs, plhs, prhs[0]);  // spec = grl_env(file)
      return;
    }
    throw UserError("Unknown command.");
  }
  if (!s.tree) throw UserError("Not initialized.");
  if (cmd == "fini") {
    check_inputs(nrhs, 1);
    check_outputs(nlhs, 0);
    release();
    mexUnlock();
    return;
  }
  if (cmd == "start") {
    check_inputs(nrhs, 1);
    check_outputs(nlhs, 1);
    s.env->start(0, &s.obs);
    s.started = true;
    plhs[0] = row(s.obs.v);
    return;
  }
  // step
  check_inputs(nrhs, 2);
  check_outputs(nlhs, 4);
  if (!s.started) throw UserError("Environment not started.");
  if (nrhs < 2) throw UserError("Missing action.");
  s.action = vector_arg(prhs[1], "Invalid action.");
  if (s.action.size() != s.action_dims) throw UserError("Invalid action size.");
  double reward = 0;
  int terminal = 0;
  const double tau = s.env->step(s.action, &s.obs, &reward, &terminal);
  if (terminal != kContinue) s.started = false;  // the episode is over: 'start' again
  plhs[0] = row(s.obs.v);
  if (nlhs > 1) plhs[1] = mxCreateDoubleScalar(reward);
  if (nlhs > 2) plhs[2] = mxCreateDoubleScalar(terminal);
  if (nlhs > 3) plhs[3] = mxCreateDoubleScalar(tau);
}

}  // namespace
}  // namespace grl::mex

void mexFunction(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  static bool registered = false;
  if (!registered) {
    mexAtExit(grl::mex::at_exit);
    registered = true;
  }
  GRL_MEX_GUARDED("grl:env", grl::mex::dispatch(nlhs, plhs, nrhs, prhs));
}
