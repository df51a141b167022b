// communicator/zeromq/pub_sub and communicator/zeromq/request_reply (manual C.1, C.2; config
// facts 5.3). A message is one ZeroMQ message holding native doubles, nothing else.
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>
#include <thread>
#include <zmq.hpp>

#include "grl/communicators/communicator.h"

namespace grl {
namespace {

// One context for the process. It is never destroyed: destroying a context blocks until every
// socket is closed, which must not hang the exit of a host (Octave, Python) that leaks objects.
zmq::context_t& context() {
  static zmq::context_t* ctx = new zmq::context_t(1);
  return *ctx;
}

void declare_timeout(ConfigurationRequest* config) {
  config->push_back(CRP::Double("timeout",
                                "Seconds to wait for a message before giving up with an error "
                                "(0 = wait forever; not in the reference, which always waits)",
                                30.0)
                        .min(0));
}

int timeout_ms(double seconds) { return seconds > 0 ? static_cast<int>(seconds * 1000 + 0.5) : -1; }

std::string seconds_text(double s) {
  std::ostringstream os;
  os << s << " s";
  return os.str();
}

void send_vector(zmq::socket_t& socket, const Vector& v, const std::string& path, const std::string& peer) {
  try {
    socket.send(zmq::const_buffer(v.data(), static_cast<size_t>(v.size()) * sizeof(double)),
                zmq::send_flags::none);
  } catch (const zmq::error_t& e) {
    throw CommunicationError(path, "cannot send to " + peer + ": " + e.what());
  }
}

void recv_vector(zmq::socket_t& socket, Vector* v, double timeout, const std::string& path,
                 const std::string& peer) {
  zmq::message_t msg;
  zmq::recv_result_t got;
  try {
    got = socket.recv(msg, zmq::recv_flags::none);
  } catch (const zmq::error_t& e) {
    throw CommunicationError(path, "cannot receive from " + peer + ": " + e.what());
  }
  if (!got) {
    throw CommunicationError(path, "no message from " + peer + " within " + seconds_text(timeout) +
                                       " (the peer stopped or is not running)");
  }
  if (msg.size() % sizeof(double) != 0) {
    throw CommunicationError(path, "message of " + std::to_string(msg.size()) + " bytes from " + peer +
                                       " is not a vector of doubles");
  }
  const Eigen::Index n = static_cast<Eigen::Index>(msg.size() / sizeof(double));
  if (v->size() != n) v->resize(n);
  if (n > 0) std::memcpy(v->data(), msg.data(), msg.size());
}

void open(zmq::socket_t& socket, const std::string& address, bool bind, const std::string& path,
          const std::string& param) {
  if (address.empty()) throw ConfigError("'" + param + "' needs an address such as tcp://localhost:5555", path);
  try {
    if (bind) {
      // A socket of this process that was closed just before (an object rebuilt from the same
      // configuration) releases its address asynchronously, in the I/O thread: wait for it.
      for (int attempt = 0;; ++attempt) {
        try {
          socket.bind(address);
          break;
        } catch (const zmq::error_t& e) {
          if (e.num() != EADDRINUSE || attempt >= 40) throw;
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
      }
    } else {
      socket.connect(address);
    }
  } catch (const zmq::error_t& e) {
    throw ConfigError(std::string("cannot ") + (bind ? "bind" : "connect") + " '" + param + "' address '" +
                          address + "': " + e.what(),
                      path);
  }
}

// The optional start-up handshake on `sync`: the ZMQ_REP side binds and waits for one request,
// the ZMQ_REQ side connects and sends it, so both ends know the other is there.
void synchronize(const std::string& role, const std::string& address, double timeout, const std::string& path) {
  if (address.empty() || (role != "ZMQ_REQ" && role != "ZMQ_REP")) return;
  zmq::socket_t s(context(), role == "ZMQ_REQ" ? zmq::socket_type::req : zmq::socket_type::rep);
  s.set(zmq::sockopt::linger, 0);
  s.set(zmq::sockopt::rcvtimeo, timeout_ms(timeout));
  open(s, address, role == "ZMQ_REP", path, "sync");
  Vector token = Vector::Constant(1, 1.0), got;
  if (role == "ZMQ_REQ") {
    send_vector(s, token, path, "sync " + address);
    recv_vector(s, &got, timeout, path, "sync " + address);
  } else {
    recv_vector(s, &got, timeout, path, "sync " + address);
    send_vector(s, token, path, "sync " + address);
  }
}

// Publishes on `pub` (bound) and subscribes to `sub` (connected). role ZMQ_PUB only publishes,
// ZMQ_SUB only subscribes; ZMQ_REQ/ZMQ_REP additionally run the sync handshake on `sync`, after
// waiting until the subscriber is connected, so no message is lost. Without `sync`, messages
// published before the peer's subscription arrives are dropped (ZeroMQ's pub/sub semantics).
class ZeromqPubSub : public Communicator {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Str("role", "Role of the zeromq (Pub/Sub, Request/Reply)", "NONE")
                          .options({"NONE", "ZMQ_SUB", "ZMQ_PUB", "ZMQ_REQ", "ZMQ_REP"}));
    config->push_back(CRP::Str("sync", "Syncronization ip address", ""));
    config->push_back(CRP::Str("pub", "Publisher address", "tcp://*:5561"));
    config->push_back(CRP::Str("sub", "subscriber address", "tcp://localhost:5562"));
    declare_timeout(config);
  }

  void configure(Configuration& config) override {
    const std::string role = config.get<std::string>("role");
    timeout_ = config.get<double>("timeout");
    pub_address_ = config.get<std::string>("pub");
    sub_address_ = config.get<std::string>("sub");
    if (role != "ZMQ_SUB") {
      pub_ = zmq::socket_t(context(), zmq::socket_type::pub);
      pub_.set(zmq::sockopt::linger, 0);
      open(pub_, pub_address_, true, path(), "pub");
    }
    if (role != "ZMQ_PUB") {
      sub_ = zmq::socket_t(context(), zmq::socket_type::sub);
      sub_.set(zmq::sockopt::linger, 0);
      sub_.set(zmq::sockopt::subscribe, "");
      sub_.set(zmq::sockopt::rcvtimeo, timeout_ms(timeout_));
      // With a sync address, wait until the subscriber reached its publisher (monitoring
      // starts before connecting so that the handshake event cannot be missed).
      if (config.get<std::string>("sync").empty()) {
        open(sub_, sub_address_, false, path(), "sub");
      } else {
        open_monitored_sub(role);
      }
    }
    try {
      synchronize(role, config.get<std::string>("sync"), timeout_, path());
    } catch (const CommunicationError& e) {
      throw ConfigError(e.detail(), path());
    }
    // Subscriptions travel asynchronously: after both sides know their subscriber is connected
    // (and the sync round trip), give the subscription messages a moment to arrive.
    if (pub_ && sub_ && !config.get<std::string>("sync").empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  void open_monitored_sub(const std::string& role) {
    static std::atomic<int> counter{0};
    const std::string endpoint = "inproc://grl-monitor-" + std::to_string(counter++);
    zmq::socket_t monitor;
    const bool monitored = zmq_socket_monitor(sub_.handle(), endpoint.c_str(), ZMQ_EVENT_HANDSHAKE_SUCCEEDED) == 0;
    if (monitored) {
      monitor = zmq::socket_t(context(), zmq::socket_type::pair);
      monitor.set(zmq::sockopt::linger, 0);
      monitor.set(zmq::sockopt::rcvtimeo, timeout_ms(timeout_));
      monitor.connect(endpoint);
    }
    open(sub_, sub_address_, false, path(), "sub");
    if (!monitored) return;
    zmq::message_t event, address;
    if (!monitor.recv(event, zmq::recv_flags::none)) {
      zmq_socket_monitor(sub_.handle(), nullptr, 0);
      throw ConfigError("no publisher at " + sub_address_ + " within " + seconds_text(timeout_), path());
    }
    (void)monitor.recv(address, zmq::recv_flags::none);
    zmq_socket_monitor(sub_.handle(), nullptr, 0);
  }

  void send(const Vector& message) override {
    if (!pub_) throw CommunicationError(path(), "role ZMQ_SUB cannot send");
    send_vector(pub_, message, path(), "publisher " + pub_address_);
  }

  void recv(Vector* message) override {
    if (!sub_) throw CommunicationError(path(), "role ZMQ_PUB cannot receive");
    recv_vector(sub_, message, timeout_, path(), "subscription " + sub_address_);
  }

 private:
  zmq::socket_t pub_, sub_;
  std::string pub_address_, sub_address_;
  double timeout_ = 30;
};

GRL_REGISTER_TYPE(ZeromqPubSub, "communicator/zeromq/pub_sub",
                  "Zeromq class to establish a link by sending messages asynchronously (publisher/subscriber)",
                  "communicator/zeromq");

// ZMQ_REQ connects to `addr` and must alternate send, recv; ZMQ_REP binds `addr` and alternates
// recv, send.
class ZeromqRequestReply : public Communicator {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Str("role", "Role of the zeromq (Pub/Sub, Request/Reply)", "ZMQ_REQ")
                          .options({"ZMQ_REQ", "ZMQ_REP"}));
    config->push_back(CRP::Str("sync", "Syncronization ip address", ""));
    config->push_back(CRP::Str("addr", "Address", "tcp://localhost:5555"));
    declare_timeout(config);
  }

  void configure(Configuration& config) override {
    const std::string role = config.get<std::string>("role");
    timeout_ = config.get<double>("timeout");
    address_ = config.get<std::string>("addr");
    requester_ = role == "ZMQ_REQ";
    socket_ = zmq::socket_t(context(), requester_ ? zmq::socket_type::req : zmq::socket_type::rep);
    socket_.set(zmq::sockopt::linger, 0);
    socket_.set(zmq::sockopt::rcvtimeo, timeout_ms(timeout_));
    open(socket_, address_, !requester_, path(), "addr");
    try {
      synchronize(role, config.get<std::string>("sync"), timeout_, path());
    } catch (const CommunicationError& e) {
      throw ConfigError(e.detail(), path());
    }
  }

  void send(const Vector& message) override {
    if (requester_ == awaiting_reply_) {
      throw CommunicationError(path(), requester_ ? "a request is still waiting for its reply"
                                                  : "a reply needs a request first");
    }
    send_vector(socket_, message, path(), address_);
    awaiting_reply_ = requester_;
  }

  void recv(Vector* message) override {
    if (requester_ != awaiting_reply_) {
      throw CommunicationError(path(), requester_ ? "nothing was requested" : "the last request was not answered");
    }
    recv_vector(socket_, message, timeout_, path(), address_);
    awaiting_reply_ = !requester_;
  }

 private:
  zmq::socket_t socket_;
  std::string address_;
  double timeout_ = 30;
  bool requester_ = true;
  // REQ: a request was sent; REP: a request was received and needs its reply.
  bool awaiting_reply_ = false;
};

GRL_REGISTER_TYPE(ZeromqRequestReply, "communicator/zeromq/request_reply",
                  "Zeromq class to establish a link by sending messages synchronously (request/reply)");

}  // namespace
}  // namespace grl
