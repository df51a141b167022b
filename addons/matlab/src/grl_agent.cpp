// grl_agent MEX (manual 9.2, config facts 5.2):
//   grl_agent('init', file)
//   a = grl_agent('start', o)
//   a = grl_agent('step', d, r, o)       (d: step time, r: reward)
//   grl_agent('end', d, r[, o])          (absorbing end; returns [] if an output is asked for)
//   grl_agent('fini')
#include <cstdio>

#include "grl/agents/agent.h"
#include "mex_common.h"

namespace grl::mex {
namespace {

struct State {
  std::unique_ptr<ConfigTree> tree;
  Agent* agent = nullptr;
  bool started = false;
  Eigen::Index observation_dims = -1;  // fixed by the first observation
  Observation obs;
  Action action;
};

State& state() {
  static State* s = new State();
  return *s;
}

void release() {
  State& s = state();
  s.agent = nullptr;
  s.tree.reset();
  s.started = false;
  s.observation_dims = -1;
}

void at_exit() { release(); }

void observation(const mxArray* a, State& s) {
  s.obs.v = vector_arg(a, "Invalid state.");
  if (s.observation_dims >= 0 && s.obs.v.size() != s.observation_dims) throw UserError("Invalid state size.");
  s.observation_dims = s.obs.v.size();
  s.obs.absorbing = false;
}

void dispatch(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 1 || !mxIsChar(prhs[0])) throw UserError("Missing function name.");
  const std::string cmd = string_arg(prhs[0]);
  State& s = state();
  if (cmd == "init") {
    check_inputs(nrhs, 2);
    check_outputs(nlhs, 0);
    if (s.tree) throw UserError("Already initialized.");
    if (nrhs < 2 || string_arg(prhs[1]).empty()) throw UserError("Missing configuration file name.");
    std::unique_ptr<ConfigTree> tree = load(string_arg(prhs[1]));
    Agent* agent = tree->get<Agent>("agent");
    if (agent == nullptr && tree->find("agent") == nullptr) agent = tree->get<Agent>("experiment/agent");
    if (agent == nullptr) throw UserError("Configuration file does not specify a valid agent.");
    s.tree = std::move(tree);
    s.agent = agent;
    s.started = false;
    s.observation_dims = -1;
    mexLock();
    return;
  }
  if (cmd != "start" && cmd != "step" && cmd != "end" && cmd != "fini") throw UserError("Unknown command.");
  if (!s.tree) throw UserError("Not initialized.");
  if (cmd == "fini") {
    check_inputs(nrhs, 1);
    check_outputs(nlhs, 0);
    release();
    mexUnlock();
    return;
  }
  if (cmd == "start") {
    check_inputs(nrhs, 2);
    check_outputs(nlhs, 1);
    if (nrhs < 2) throw UserError("Missing state.");
    observation(prhs[1], s);
    s.agent->start(s.obs, &s.action);
    s.started = true;
    plhs[0] = row(s.action.v);
    return;
  }
  const bool end = cmd == "end";
  check_inputs(nrhs, 4);
  check_outputs(nlhs, 1);
  if (nrhs < 2) throw UserError("Missing tau.");
  const double tau = scalar_arg(prhs[1], "Invalid tau.");
  if (nrhs < 3) throw UserError("Missing reward.");
  const double reward = scalar_arg(prhs[2], "Invalid reward.");
  if (nrhs < 4 && !end) throw UserError("Missing state.");
  if (!s.started) throw UserError("Agent not started.");
  if (nrhs >= 4) observation(prhs[3], s);  // 'end' without a state reuses the last one
  if (end) {
    s.obs.absorbing = true;
    s.agent->end(tau, s.obs, reward);
    s.started = false;
    if (nlhs > 0) plhs[0] = mxCreateDoubleMatrix(0, 0, mxREAL);
    return;
  }
  s.agent->step(tau, s.obs, reward, &s.action);
  plhs[0] = row(s.action.v);
}

}  // namespace
}  // namespace grl::mex

void mexFunction(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  static bool registered = false;
  if (!registered) {
    mexAtExit(grl::mex::at_exit);
    registered = true;
  }
  GRL_MEX_GUARDED("grl:agent", grl::mex::dispatch(nlhs, plhs, nrhs, prhs));
}
