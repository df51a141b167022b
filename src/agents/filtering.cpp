// agent/filtering and agent/sub/filtering: pass a rearranged observation to a downstream agent
// and rearrange its action on the way back.
//
//   downstream observation[j] = observation[observation_idx[j]]   (0 where the index is -1)
//   upstream action[j]        = downstream action[action_idx[j]]  (0 where the index is -1)
//
// An empty index vector passes the vector unchanged. `action_dims` (the downstream agent's
// number of action dimensions, 0 = not checked) lets configuration errors surface at load time.
#include <cmath>

#include "grl/agents/agent.h"
#include "grl/core/text.h"

namespace grl {
namespace {

class Filter {
 public:
  static void request(ConfigurationRequest* config) {
    config->push_back(CRP::Vec("observation_idx", "Index vector for downstream observation (-1=pad)", Vector()).min(-1));
    config->push_back(CRP::Vec("action_idx", "Index vector for upstream action (-1=pad)", Vector()).min(-1));
    config->push_back(CRP::Int("action_dims", "Number of downstream action dimensions (0 = not checked)", 0));
  }

  void configure(const Configuration& config, const std::string& path) {
    observation_idx_ = indices(config.get<Vector>("observation_idx"), "observation_idx", path);
    action_idx_ = indices(config.get<Vector>("action_idx"), "action_idx", path);
    const int64_t dims = config.get<int64_t>("action_dims");
    for (int64_t i : action_idx_) {
      if (dims > 0 && i >= dims) {
        throw ConfigError("'action_idx' refers to downstream action element " + std::to_string(i) +
                              " but there are only " + std::to_string(dims),
                          path);
      }
    }
    path_ = path;
  }

  void observation(const Observation& in, Observation* out) const {
    out->u = in.u;
    out->absorbing = in.absorbing;
    map(observation_idx_, in.v, &out->v, "observation");
  }

  void action(const Vector& in, Vector* out) const { map(action_idx_, in, out, "downstream action"); }

 private:
  static std::vector<int64_t> indices(const Vector& v, const char* name, const std::string& path) {
    std::vector<int64_t> out;
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (v[i] != std::floor(v[i])) {
        throw ConfigError(std::string("'") + name + "' must hold integer indices or -1, found " + text::format_vector(v),
                          path);
      }
      out.push_back(static_cast<int64_t>(v[i]));
    }
    return out;
  }

  void map(const std::vector<int64_t>& idx, const Vector& in, Vector* out, const char* what) const {
    if (idx.empty()) {
      *out = in;
      return;
    }
    if (out->size() != static_cast<Eigen::Index>(idx.size())) out->resize(static_cast<Eigen::Index>(idx.size()));
    for (size_t j = 0; j < idx.size(); ++j) {
      const int64_t i = idx[j];
      if (i >= in.size()) {
        throw ConfigError(std::string("index ") + std::to_string(i) + " is beyond the " + what + " (" +
                              std::to_string(in.size()) + " elements)",
                          path_);
      }
      (*out)[static_cast<Eigen::Index>(j)] = i < 0 ? 0.0 : in[i];
    }
  }

  std::vector<int64_t> observation_idx_, action_idx_;
  std::string path_;
};

template <class Base, class Downstream>
class FilteringAgentT : public Base {
 public:
  void start(const Observation& obs, Action* action) override {
    filter_.observation(obs, &down_obs_);
    agent_->start(down_obs_, &down_action_);
    up(action);
  }
  void step(double tau, const Observation& obs, double reward, Action* action) override {
    filter_.observation(obs, &down_obs_);
    agent_->step(tau, down_obs_, reward, &down_action_);
    up(action);
  }
  void end(double tau, const Observation& obs, double reward) override {
    filter_.observation(obs, &down_obs_);
    agent_->end(tau, down_obs_, reward);
  }
  void report(std::ostream& os) const override { agent_->report(os); }
  void report_columns(std::vector<std::string>* names) const override { agent_->report_columns(names); }

 protected:
  void configure_filter(Configuration& config) {
    agent_ = &config.require<Downstream>("agent");
    filter_.configure(config, this->path());
  }
  void up(Action* action) {
    filter_.action(down_action_.v, &action->v);
    action->type = down_action_.type;
    action->logp = down_action_.logp;
  }

  Downstream* agent_ = nullptr;
  Filter filter_;
  Observation down_obs_;
  Action down_action_;
};

class FilteringAgent : public FilteringAgentT<Agent, Agent> {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    Filter::request(config);
    config->push_back(CRP::Obj("agent", "agent", "Downstream agent"));
  }
  void configure(Configuration& config) override { configure_filter(config); }
};

GRL_REGISTER_TYPE(FilteringAgent, "agent/filtering", "Agent that filters incoming observations and outgoing actions");

class FilteringSubAgent : public FilteringAgentT<SubAgent, SubAgent> {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    Filter::request(config);
    config->push_back(CRP::Obj("agent", "agent/sub", "Downstream subagent"));
  }
  void configure(Configuration& config) override { configure_filter(config); }
  double confidence(const Observation& obs) override {
    filter_.observation(obs, &down_obs_);
    return agent_->confidence(down_obs_);
  }
};

GRL_REGISTER_TYPE(FilteringSubAgent, "agent/sub/filtering",
                  "Subagent that filters incoming observations and outgoing actions");

}  // namespace
}  // namespace grl
