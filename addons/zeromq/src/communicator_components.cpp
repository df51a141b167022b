// agent/communicator, environment/communicator and representation/communicator (manual A.2, G.1,
// R.2; config facts 5.3): GRL components whose work is done by another process, reached through
// a communicator. Message layouts are in docs/interop.md.
#include <chrono>
#include <iomanip>

#include "grl/agents/agent.h"
#include "grl/communicators/communicator.h"
#include "grl/environments/environment.h"
#include "grl/representations/representation.h"
#if __has_include("grl/misc/converter.h")
#include "grl/misc/converter.h"
#define GRL_HAVE_CONVERTER 1
#endif

namespace grl {
namespace {

// Sends observations (with the reward and an end code) to a remote agent and returns the actions
// it replies:
//   start: [test, obs...]            -> action
//   step:  [test, obs..., reward, 0] -> action
//   end:   [test, obs..., reward, 2] -> reply (ignored)
class CommunicatorAgent : public Agent {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("communicator", "communicator",
                               "Comunicator which exchanges messages with an actual/virtual env"));
    config->push_back(CRP::Int("observation_dims", "int.observation_dims", "Number of observation dimensions", 1)
                          .min(1)
                          .system());
    config->push_back(CRP::Int("action_dims", "int.action_dims", "Number of action dimensions", 1).min(1).system());
    config->push_back(CRP::Vec("action_min", "vector.action_min", "Lower limit of action", Vector()).system());
    config->push_back(CRP::Vec("action_max", "vector.action_max", "Upper limit of action", Vector()).system());
    config->push_back(CRP::Int("test", "int.test", "Selection of a learning/testing agent role", 0).range(0, 1));
  }

  void configure(Configuration& config) override {
    communicator_ = &config.require<Communicator>("communicator");
    observation_dims_ = config.get<int>("observation_dims");
    action_dims_ = config.get<int>("action_dims");
    test_ = config.get<int>("test");
    const Vector lo = config.get<Vector>("action_min"), hi = config.get<Vector>("action_max");
    if ((lo.size() != 0 && lo.size() != action_dims_) || (hi.size() != 0 && hi.size() != action_dims_)) {
      throw ConfigError("action_min and action_max need action_dims = " + std::to_string(action_dims_) +
                            " elements, found " + std::to_string(lo.size()) + " and " + std::to_string(hi.size()),
                        path());
    }
    message_.resize(observation_dims_ + 3);
  }

  void start(const Observation& obs, Action* action) override {
    fill(obs, 0, false);
    exchange(observation_dims_ + 1, action);
  }

  void step(double tau, const Observation& obs, double reward, Action* action) override {
    fill(obs, reward, true);
    message_[observation_dims_ + 2] = 0;
    exchange(observation_dims_ + 3, action);
  }

  void end(double tau, const Observation& obs, double reward) override {
    fill(obs, reward, true);
    message_[observation_dims_ + 2] = 2;
    send_.resize(observation_dims_ + 3);
    send_ = message_;
    communicator_->send(send_);
    communicator_->recv(&reply_);
  }

 private:
  void fill(const Observation& obs, double reward, bool with_reward) {
    if (obs.size() != observation_dims_) {
      throw ConfigError("observation has " + std::to_string(obs.size()) + " elements, expected observation_dims = " +
                            std::to_string(observation_dims_),
                        path());
    }
    message_[0] = test_;
    message_.segment(1, observation_dims_) = obs.v;
    if (with_reward) message_[observation_dims_ + 1] = reward;
  }

  void exchange(Eigen::Index n, Action* action) {
    send_.resize(n);
    send_ = message_.head(n);
    communicator_->send(send_);
    communicator_->recv(&reply_);
    if (reply_.size() != action_dims_) {
      throw CommunicationError(path(), "the remote agent replied " + std::to_string(reply_.size()) +
                                           " numbers, expected action_dims = " + std::to_string(action_dims_));
    }
    action->v = reply_;
    action->type = ActionType::kUndefined;
  }

  Communicator* communicator_ = nullptr;
  int observation_dims_ = 1, action_dims_ = 1, test_ = 0;
  Vector message_, send_, reply_;
};

GRL_REGISTER_TYPE(CommunicatorAgent, "agent/communicator", "Communicator agent which connects GRL to a remote agent",
                  "agent/zeromq", "policy/zeromq");

// An environment run by another process. It receives what agent/communicator sends,
//   [test, obs...] at the start of an episode and [test, obs..., reward, terminal] after a step,
// and replies actions (after conversion by the optional converter).
class CommunicatorEnvironment : public Environment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("converter", "converter", "Convert states and actions if needed").optional());
    config->push_back(CRP::Obj("communicator", "communicator",
                               "Comunicator which exchanges messages with an actual/virtual environment"));
    config->push_back(CRP::Int("target_obs_dims", "Observation dimension of a target (0 = from the first message)", 0));
    config->push_back(CRP::Int("target_action_dims", "Action dimension of a target (0 = any)", 0));
    config->push_back(CRP::Int("benchmark_delays", "Report the mean and largest wait for an observation", 0)
                          .range(0, 1));
    config->push_back(CRP::Double("tau",
                                  "Step duration given to the agent (0 = wall time between observations, as "
                                  "the reference)",
                                  0.0)
                          .min(0));
  }

  void configure(Configuration& config) override {
    communicator_ = &config.require<Communicator>("communicator");
#ifdef GRL_HAVE_CONVERTER
    converter_ = config.object<Converter>("converter");
#else
    if (config.object<Configurable>("converter") != nullptr) {
      throw ConfigError("this build has no converter support (converter/* types are missing)", path());
    }
#endif
    obs_dims_ = config.get<int>("target_obs_dims");
    action_dims_ = config.get<int>("target_action_dims");
    benchmark_ = config.get<bool>("benchmark_delays");
    fixed_tau_ = config.get<double>("tau");
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") {
      delay_sum_ = delay_max_ = 0;
      delays_ = 0;
    }
  }

  void start(int test, Observation* obs) override {
    if (!stashed_) {
      if (owe_reply_) {  // the remote side waits for the answer to its last message
        zero_.setZero(action_dims_ > 0 ? action_dims_ : last_action_size_);
        communicator_->send(zero_);
      }
      receive();
      if (obs_dims_ == 0) obs_dims_ = static_cast<int>(msg_.size()) - 1;
    }
    stashed_ = false;
    const int n = static_cast<int>(msg_.size());
    if (n != obs_dims_ + 1 && n != obs_dims_ + 3) bad_size(n);
    observe(obs);
    owe_reply_ = true;
  }

  double step(const Vector& action, Observation* obs, double* reward, int* terminal) override {
    if (!owe_reply_) throw CommunicationError(path(), "step before start");
#ifdef GRL_HAVE_CONVERTER
    if (converter_) {
      converter_->convert_action(action, &converted_);
    } else {
      converted_ = action;
    }
#else
    converted_ = action;
#endif
    if (action_dims_ > 0 && converted_.size() != action_dims_) {
      throw ConfigError("action has " + std::to_string(converted_.size()) + " elements, expected target_action_dims = " +
                            std::to_string(action_dims_),
                        path());
    }
    last_action_size_ = converted_.size();
    communicator_->send(converted_);
    const double tau = receive();
    const int n = static_cast<int>(msg_.size());
    if (n == obs_dims_ + 1) {
      // A start message: the remote episode ended without an absorbing state. Keep it for the
      // next start and end this episode as a timeout, in the last observed state.
      stashed_ = true;
      *reward = 0;
      *terminal = kTimeout;
      obs->v = last_obs_;
      obs->absorbing = false;
      return fixed_tau_ > 0 ? fixed_tau_ : 0.0;
    }
    if (n != obs_dims_ + 3) bad_size(n);
    observe(obs);
    *reward = msg_[obs_dims_ + 1];
    const double code = msg_[obs_dims_ + 2];
    *terminal = code == 2 ? kAbsorbing : code == 1 ? kTimeout : kContinue;
    obs->absorbing = *terminal == kAbsorbing;
    owe_reply_ = true;
    return fixed_tau_ > 0 ? fixed_tau_ : tau;
  }

  void report(std::ostream& os) const override {
    if (!benchmark_) return;
    os << ' ' << std::setw(15) << std::fixed << std::setprecision(6) << (delays_ ? delay_sum_ / delays_ : 0.0) << ' '
       << std::setw(15) << delay_max_;
  }
  void report_columns(std::vector<std::string>* names) const override {
    if (benchmark_) names->insert(names->end(), {"Mean delay", "Max delay"});
  }

 private:
  // Receives the next message; returns the seconds since the previous one.
  double receive() {
    const auto before = std::chrono::steady_clock::now();
    communicator_->recv(&msg_);
    const auto now = std::chrono::steady_clock::now();
    const double wait = std::chrono::duration<double>(now - before).count();
    delay_sum_ += wait;
    delay_max_ = std::max(delay_max_, wait);
    ++delays_;
    const double since = have_last_ ? std::chrono::duration<double>(now - last_).count() : 0.0;
    last_ = now;
    have_last_ = true;
    owe_reply_ = true;
    return since;
  }

  void observe(Observation* obs) {
    raw_ = msg_.segment(1, obs_dims_);
#ifdef GRL_HAVE_CONVERTER
    if (converter_) {
      converter_->convert_state(raw_, &obs->v);
    } else {
      obs->v = raw_;
    }
#else
    obs->v = raw_;
#endif
    obs->absorbing = false;
    last_obs_ = obs->v;
  }

  [[noreturn]] void bad_size(int n) const {
    throw CommunicationError(path(), "message of " + std::to_string(n) + " numbers; expected " +
                                         std::to_string(obs_dims_ + 1) + " ([test, observation]) or " +
                                         std::to_string(obs_dims_ + 3) + " ([test, observation, reward, terminal])");
  }

  Communicator* communicator_ = nullptr;
#ifdef GRL_HAVE_CONVERTER
  Converter* converter_ = nullptr;
#endif
  int obs_dims_ = 0, action_dims_ = 0;
  bool benchmark_ = false;
  double fixed_tau_ = 0;
  bool owe_reply_ = false, stashed_ = false, have_last_ = false;
  Eigen::Index last_action_size_ = 0;
  Vector msg_, raw_, converted_, zero_, last_obs_;
  std::chrono::steady_clock::time_point last_;
  double delay_sum_ = 0, delay_max_ = 0;
  int64_t delays_ = 0;
};

GRL_REGISTER_TYPE(CommunicatorEnvironment, "environment/communicator",
                  "Communicator environment which interects with a real environment by sending and receiving "
                  "messages");

// A representation held by another process (e.g. a Python learner). Every request is answered:
//   READ     [0, x...]                    -> [y...] (outputs numbers)
//   WRITE    [1, x..., target..., alpha]  -> ignored reply
//   UPDATE   [2, x..., delta...]          -> ignored reply
//   FINALIZE [3]                          -> ignored reply
// x is the projection's dense feature vector (use an identity or other dense projector).
class CommunicatorRepresentation : public Representation {
 public:
  enum Code { kRead = 0, kWrite = 1, kUpdate = 2, kFinalize = 3 };

  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("inputs", "Number of input dimensions", 1).min(1));
    config->push_back(CRP::Int("outputs", "Number of output dimensions", 1).min(1));
    config->push_back(CRP::Obj("communicator", "communicator",
                               "Communicator which exchanges messages with the out-of-process representation"));
  }

  void configure(Configuration& config) override {
    inputs_ = config.get<int>("inputs");
    outputs_ = config.get<int>("outputs");
    communicator_ = &config.require<Communicator>("communicator");
  }

  size_t outputs() const override { return static_cast<size_t>(outputs_); }

  void read(const Projection& p, Vector* result) const override {
    begin(kRead, p, 0);
    communicator_->send(msg_);
    communicator_->recv(result);
    if (result->size() != outputs_) {
      throw CommunicationError(path(), "the remote representation replied " + std::to_string(result->size()) +
                                           " numbers, expected outputs = " + std::to_string(outputs_));
    }
  }

  double value(const Projection& p) const override {
    read(p, &out_);
    return out_[0];
  }

  void update(const Projection& p, const Vector& delta) override {
    check_outputs(delta);
    begin(kUpdate, p, outputs_);
    msg_.tail(outputs_) = delta;
    transact();
  }

  void update(const Projection& p, double delta) override {
    delta_.setZero(outputs_);
    delta_[0] = delta;
    update(p, delta_);
  }

  void write(const Projection& p, const Vector& target, double alpha) override {
    check_outputs(target);
    begin(kWrite, p, outputs_ + 1);
    msg_.segment(1 + inputs_, outputs_) = target;
    msg_[msg_.size() - 1] = alpha;
    transact();
  }

  void finalize() override {
    msg_.resize(1);
    msg_[0] = kFinalize;
    transact();
  }

 private:
  void begin(Code code, const Projection& p, Eigen::Index extra) const {
    if (p.kind != Projection::Kind::kDense || p.dense.size() != inputs_) {
      throw ConfigError("needs a dense projection of inputs = " + std::to_string(inputs_) +
                            " features (use e.g. projector/identity)",
                        path());
    }
    msg_.resize(1 + inputs_ + extra);
    msg_[0] = code;
    msg_.segment(1, inputs_) = p.dense;
  }

  void check_outputs(const Vector& v) const {
    if (v.size() != outputs_) {
      throw ConfigError("expected " + std::to_string(outputs_) + " outputs, found " + std::to_string(v.size()), path());
    }
  }

  void transact() {
    communicator_->send(msg_);
    communicator_->recv(&out_);
  }

  int inputs_ = 1, outputs_ = 1;
  Communicator* communicator_ = nullptr;
  mutable Vector msg_, out_;
  Vector delta_;
};

GRL_REGISTER_TYPE(CommunicatorRepresentation, "representation/communicator", "Interface to an out-of-process representation");

}  // namespace
}  // namespace grl
