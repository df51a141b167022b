// The Python module `grl` (pybind11): environments, agents and experiments built from the same
// YAML configurations as grld, with numpy arrays and Gymnasium's conventions (without needing
// Gymnasium). See docs/interop.md.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "grl/agents/agent.h"
#include "grl/core/log.h"
#include "grl/core/stop.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/experiments/experiment.h"

namespace py = pybind11;

namespace grl::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

PyObject* g_config_error = nullptr;  // grl.ConfigError (never released)
PyObject* g_error = nullptr;         // grl.Error

Array to_numpy(const Vector& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

Vector from_numpy(const py::handle& h, const char* what) {
  Array a;
  try {
    a = Array::ensure(h);
  } catch (const py::error_already_set&) {
    a = Array();
  }
  if (!a) throw py::type_error(std::string(what) + " must be a sequence of numbers");
  if (a.ndim() > 1 && a.size() != std::max<py::ssize_t>(a.shape(0), a.shape(a.ndim() - 1))) {
    throw py::value_error(std::string(what) + " must be one-dimensional");
  }
  Vector v(static_cast<Eigen::Index>(a.size()));
  std::copy(a.data(), a.data() + a.size(), v.data());
  return v;
}

// A configuration tree loaded from a file path or YAML text, with optional path=value overrides.
std::unique_ptr<ConfigTree> load(const std::string& config, uint64_t seed,
                                 const std::map<std::string, py::object>& overrides) {
  ConfigTree::Options options;
  options.seed = seed;
  options.seed_given = true;
  auto tree = std::make_unique<ConfigTree>(options);
  const bool one_line = config.find('\n') == std::string::npos;
  std::error_code ec;
  if (one_line && std::filesystem::is_regular_file(config, ec)) {
    tree->load_file(config);
  } else if (one_line && (config.ends_with(".yaml") || config.ends_with(".yml"))) {
    throw ConfigError("no such configuration file: " + config);
  } else {
    tree->load_string(config, "<python>");
  }
  for (const auto& [path, value] : overrides) {
    tree->override_value(path, py::str(value).cast<std::string>());
  }
  tree->instantiate();
  return tree;
}

// The object at `primary` or, in a full experiment, `fallback`.
template <class T>
T* find_object(const ConfigTree& tree, const std::string& primary, const std::string& fallback,
               const std::string& kind) {
  for (const std::string& p : {primary, fallback}) {
    if (tree.find(p) == nullptr) continue;
    T* t = tree.get<T>(p);
    if (t == nullptr) throw ConfigError("'" + p + "' is not " + kind, p);
    return t;
  }
  throw ConfigError("the configuration has no top-level '" + primary + "' (nor '" + fallback + "')");
}

// A provided value of the environment (or of its task), for the spaces.
const Value* spec_value(const ConfigTree& tree, const std::string& env_path, const std::string& name) {
  for (const std::string& p : {env_path + "/" + name, env_path + "/task/" + name}) {
    if (const Value* v = tree.value(p)) return v;
  }
  return nullptr;
}

struct Box {
  Array low, high;
  py::tuple shape;
  py::object dtype;
  std::string repr() const {
    return "Box(" + py::str(py::handle(low)).cast<std::string>() + ", " + py::str(py::handle(high)).cast<std::string>() + ", (" +
           std::to_string(low.size()) + ",), float64)";
  }
};

// The box of the environment's provided `<prefix>_min/_max`; none if it (and its task) provide
// no ranges (e.g. environment/rpc).
std::optional<Box> make_box(const ConfigTree& tree, const std::string& env, const std::string& prefix) {
  const Value* lo = spec_value(tree, env, prefix + "_min");
  const Value* hi = spec_value(tree, env, prefix + "_max");
  if (!lo || !hi || !std::holds_alternative<Vector>(*lo) || !std::holds_alternative<Vector>(*hi)) {
    return std::nullopt;
  }
  Box b;
  b.low = to_numpy(std::get<Vector>(*lo));
  b.high = to_numpy(std::get<Vector>(*hi));
  b.shape = py::make_tuple(b.low.size());
  b.dtype = py::module_::import("numpy").attr("float64");
  return b;
}

class PyEnvironment {
 public:
  PyEnvironment(const std::string& config, uint64_t seed, std::map<std::string, py::object> overrides)
      : config_(config), seed_(seed), overrides_(std::move(overrides)) {
    build(seed);
  }

  py::tuple reset(std::optional<uint64_t> seed, std::optional<py::dict> options) {
    if (seed && *seed != seed_) build(*seed);  // a new seed: a fresh tree, as grld -s
    int test = 0;
    if (options && options->contains("test")) test = (*options)["test"].cast<int>();
    {
      py::gil_scoped_release release;
      env_->start(test, &obs_);
    }
    started_ = true;
    py::dict info;
    return py::make_tuple(to_numpy(obs_.v), info);
  }

  py::tuple step(const py::handle& action) {
    if (!started_) throw py::value_error("call reset() before step() (the episode is over or not started)");
    action_ = from_numpy(action, "action");
    if (action_dims_ >= 0 && action_.size() != action_dims_) {
      throw py::value_error("action has " + std::to_string(action_.size()) + " elements, the environment takes " +
                            std::to_string(action_dims_));
    }
    double reward = 0, tau;
    int terminal = 0;
    {
      py::gil_scoped_release release;
      tau = env_->step(action_, &obs_, &reward, &terminal);
    }
    if (terminal != kContinue) started_ = false;
    py::dict info;
    info["tau"] = tau;
    return py::make_tuple(to_numpy(obs_.v), reward, terminal == kAbsorbing, terminal == kTimeout, info);
  }

  void close() {
    env_ = nullptr;
    tree_.reset();
    started_ = false;
  }

  const std::optional<Box>& observation_space() const { return observation_space_; }
  const std::optional<Box>& action_space() const { return action_space_; }
  py::tuple reward_range() const { return reward_range_; }
  std::string path() const { return path_; }

 private:
  void build(uint64_t seed) {
    auto tree = load(config_, seed, overrides_);
    Environment* env = find_object<Environment>(*tree, "environment", "experiment/environment", "an environment");
    path_ = env->path();
    observation_space_ = make_box(*tree, path_, "observation");
    action_space_ = make_box(*tree, path_, "action");
    const Value* rmin = spec_value(*tree, path_, "reward_min");
    const Value* rmax = spec_value(*tree, path_, "reward_max");
    auto num = [](const Value* v, double fallback) {
      if (v && std::holds_alternative<double>(*v)) return std::get<double>(*v);
      if (v && std::holds_alternative<int64_t>(*v)) return static_cast<double>(std::get<int64_t>(*v));
      return fallback;
    };
    reward_range_ = py::make_tuple(num(rmin, -kInf), num(rmax, kInf));
    action_dims_ = action_space_ ? static_cast<Eigen::Index>(action_space_->low.size()) : -1;
    tree_ = std::move(tree);
    env_ = env;
    seed_ = seed;
    started_ = false;
  }

  std::string config_;
  uint64_t seed_;
  std::map<std::string, py::object> overrides_;
  std::unique_ptr<ConfigTree> tree_;
  Environment* env_ = nullptr;
  std::string path_;
  std::optional<Box> observation_space_, action_space_;  // none without provided ranges
  py::tuple reward_range_;
  Eigen::Index action_dims_ = -1;  // -1: unknown, not checked
  Observation obs_;
  Vector action_;
  bool started_ = false;
};

class PyAgent {
 public:
  PyAgent(const std::string& config, uint64_t seed, const std::map<std::string, py::object>& overrides)
      : tree_(load(config, seed, overrides)) {
    agent_ = find_object<Agent>(*tree_, "agent", "experiment/agent", "an agent");
  }

  Array start(const py::handle& obs) {
    obs_.v = from_numpy(obs, "observation");
    obs_.absorbing = false;
    {
      py::gil_scoped_release release;
      agent_->start(obs_, &action_);
    }
    started_ = true;
    return to_numpy(action_.v);
  }

  Array step(const py::handle& obs, double reward, double tau) {
    if (!started_) throw py::value_error("call start() before step()");
    obs_.v = from_numpy(obs, "observation");
    {
      py::gil_scoped_release release;
      agent_->step(tau, obs_, reward, &action_);
    }
    return to_numpy(action_.v);
  }

  void end(double reward, const py::object& obs, double tau) {
    if (!started_) throw py::value_error("call start() before end()");
    if (!obs.is_none()) obs_.v = from_numpy(obs, "observation");
    obs_.absorbing = true;
    {
      py::gil_scoped_release release;
      agent_->end(tau, obs_, reward);
    }
    started_ = false;
  }

  std::string path() const { return agent_->path(); }

 private:
  std::unique_ptr<ConfigTree> tree_;
  Agent* agent_ = nullptr;
  Observation obs_;
  Action action_;
  bool started_ = false;
};

class PyExperiment {
 public:
  PyExperiment(const std::string& config, uint64_t seed, const std::map<std::string, py::object>& overrides)
      : tree_(load(config, seed, overrides)) {
    experiment_ = find_object<Experiment>(*tree_, "experiment", "experiment", "an experiment");
  }

  Array run() {
    Vector curve;
    {
      py::gil_scoped_release release;
      curve = experiment_->run();
    }
    return to_numpy(curve);
  }

  std::string dump() const { return tree_->dump(); }

 private:
  std::unique_ptr<ConfigTree> tree_;
  Experiment* experiment_ = nullptr;
};

py::object value_to_python(const Value& v) {
  if (std::holds_alternative<int64_t>(v)) return py::int_(std::get<int64_t>(v));
  if (std::holds_alternative<double>(v)) return py::float_(std::get<double>(v));
  if (std::holds_alternative<Vector>(v)) return py::cast(std::vector<double>(std::get<Vector>(v).data(),
                                                                             std::get<Vector>(v).data() +
                                                                                 std::get<Vector>(v).size()));
  if (std::holds_alternative<std::string>(v)) return py::str(std::get<std::string>(v));
  return py::none();
}

// {type: {description, aliases, parameters: [{name, type, kind, description, default, ...}]}}
py::dict catalogue() {
  py::dict out;
  for (const TypeInfo* t : Registry::instance().types()) {
    py::dict entry;
    entry["description"] = t->description;
    entry["aliases"] = t->aliases;
    py::list params;
    for (const ParamSpec& p : t->request()) {
      py::dict d;
      d["name"] = p.name;
      d["type"] = p.type_string();
      d["kind"] = kind_name(p.kind);
      d["description"] = p.description;
      d["mutability"] = mutability_name(p.mutability);
      if (!p.provided()) {
        d["default"] = value_to_python(p.default_value);
        d["optional"] = p.optional;
        if (p.numeric()) {
          d["min"] = p.min;
          d["max"] = p.max;
        }
        if (!p.options.empty()) d["options"] = p.options;
      }
      params.append(d);
    }
    entry["parameters"] = params;
    out[py::str(t->name)] = entry;
  }
  return out;
}

}  // namespace
}  // namespace grl::python

PYBIND11_MODULE(grl, m) {
  using namespace grl::python;
  namespace g = grl;
  m.doc() = "GRL: reinforcement-learning components configured with YAML (see docs/interop.md)";

  static py::exception<g::Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<g::ConfigError> config_error(m, "ConfigError", error.ptr());
  g_error = error.ptr();
  g_config_error = config_error.ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const g::ConfigError& e) {
      py::object exc = py::reinterpret_borrow<py::object>(g_config_error)(e.what());
      exc.attr("path") = e.path();
      exc.attr("message") = e.message();
      PyErr_SetObject(g_config_error, exc.ptr());
    } catch (const g::Error& e) {
      PyErr_SetString(g_error, e.what());
    }
  });

  py::class_<Box>(m, "Box", "A box-shaped space (Gymnasium's Box without the dependency)")
      .def_readonly("low", &Box::low)
      .def_readonly("high", &Box::high)
      .def_readonly("shape", &Box::shape)
      .def_readonly("dtype", &Box::dtype)
      .def(
          "contains",
          [](const Box& b, const py::handle& x) {
            const g::Vector v = from_numpy(x, "x");
            if (v.size() != b.low.size()) return false;
            for (Eigen::Index i = 0; i < v.size(); ++i)
              if (v[i] < b.low.data()[i] || v[i] > b.high.data()[i]) return false;
            return true;
          },
          py::arg("x"))
      .def("__repr__", &Box::repr);

  py::class_<PyEnvironment>(m, "Environment",
                            "An environment from a configuration file or YAML text with a top-level "
                            "'environment' (or a full experiment: 'experiment/environment').")
      .def(py::init<const std::string&, uint64_t, std::map<std::string, py::object>>(), py::arg("config"),
           py::arg("seed") = 0, py::arg("overrides") = std::map<std::string, py::object>())
      .def("reset", &PyEnvironment::reset, py::arg("seed") = py::none(), py::arg("options") = py::none(),
           "Starts an episode: (observation, info). options={'test': 1} starts a test episode.")
      .def("step", &PyEnvironment::step, py::arg("action"),
           "(observation, reward, terminated, truncated, info); terminated = absorbing end, truncated = "
           "timeout; info['tau'] is the step duration.")
      .def("close", &PyEnvironment::close)
      .def_property_readonly("observation_space", &PyEnvironment::observation_space)
      .def_property_readonly("action_space", &PyEnvironment::action_space)
      .def_property_readonly("reward_range", &PyEnvironment::reward_range)
      .def_property_readonly("path", &PyEnvironment::path);

  py::class_<PyAgent>(m, "Agent",
                      "An agent from a configuration file or YAML text with a top-level 'agent' (or "
                      "'experiment/agent').")
      .def(py::init<const std::string&, uint64_t, std::map<std::string, py::object>>(), py::arg("config"),
           py::arg("seed") = 0, py::arg("overrides") = std::map<std::string, py::object>())
      .def("start", &PyAgent::start, py::arg("observation"), "First observation of an episode -> action")
      .def("step", &PyAgent::step, py::arg("observation"), py::arg("reward"), py::arg("tau") = 1.0,
           "Observation and reward after a step -> action")
      .def("end", &PyAgent::end, py::arg("reward"), py::arg("observation") = py::none(), py::arg("tau") = 1.0,
           "The episode ended in an absorbing state")
      .def_property_readonly("path", &PyAgent::path);

  py::class_<PyExperiment>(m, "Experiment", "An experiment from a configuration with a top-level 'experiment'.")
      .def(py::init<const std::string&, uint64_t, std::map<std::string, py::object>>(), py::arg("config"),
           py::arg("seed") = 0, py::arg("overrides") = std::map<std::string, py::object>())
      .def("run", &PyExperiment::run, "Runs the experiment; returns the learning curve as a numpy array")
      .def("dump", &PyExperiment::dump, "The built configuration as YAML");

  m.def("catalogue", &catalogue, "Every registered type: {name: {description, aliases, parameters}}");
  m.def("verbosity", &g::log::set_level, py::arg("level"), "Log level: 0 error ... 3 info (default) ... 5 trace");
}
