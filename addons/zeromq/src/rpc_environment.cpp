// experiment/rpc/environment (manual H.5, config facts 4.5): serves an environment over TCP, and
// environment/rpc, its client (the C++ counterpart of the reference's Matlab grl_rpc_env).
//
// Protocol (native doubles, one connection, strictly request/reply):
//   request: u8 n, n doubles. n = 0 starts an episode, otherwise it is the action of a step.
//   reply:   u8 m, m doubles (observation), double reward, u8 terminal (0/1/2), double tau.
// The reply to a start has reward 0, terminal 0 and tau 0.
#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "grl/core/log.h"
#include "grl/core/stop.h"
#include "grl/environments/environment.h"
#include "grl/experiments/experiment.h"

namespace grl {
namespace {

struct RpcError : Error {
  RpcError(const std::string& path, const std::string& what) : Error(path + ": " + what) {}
};

class Socket {
 public:
  Socket() = default;
  explicit Socket(int fd) : fd_(fd) {}
  Socket(Socket&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Socket& operator=(Socket&& o) noexcept {
    if (this != &o) {
      close();
      fd_ = o.fd_;
      o.fd_ = -1;
    }
    return *this;
  }
  ~Socket() { close(); }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  int fd() const { return fd_; }
  explicit operator bool() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// Waits until fd is readable; false on timeout (timeout <= 0: forever, but wakes up for a stop
// request every 200 ms).
bool wait_readable(int fd, double timeout) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    int r = ::poll(&p, 1, 200);
    if (r > 0) return true;
    if (r < 0 && errno != EINTR) return true;  // let the read report the error
    if (stop_requested()) return false;
    if (timeout > 0 && std::chrono::steady_clock::now() >= deadline) return false;
  }
}

// Reads exactly n bytes. Returns false on a clean end of stream before the first byte.
bool read_exact(int fd, void* data, size_t n, double timeout, const std::string& path, const std::string& peer) {
  auto* p = static_cast<char*>(data);
  size_t done = 0;
  while (done < n) {
    if (!wait_readable(fd, timeout)) {
      if (stop_requested()) throw RpcError(path, "stopped while waiting for " + peer);
      throw RpcError(path, "no data from " + peer + " within " + std::to_string(timeout) + " s");
    }
    const ssize_t r = ::recv(fd, p + done, n - done, 0);
    if (r == 0) {
      if (done == 0) return false;
      throw RpcError(path, peer + " closed the connection in the middle of a message");
    }
    if (r < 0) {
      if (errno == EINTR) continue;
      throw RpcError(path, "reading from " + peer + ": " + std::strerror(errno));
    }
    done += static_cast<size_t>(r);
  }
  return true;
}

void read_required(int fd, void* data, size_t n, double timeout, const std::string& path, const std::string& peer) {
  if (!read_exact(fd, data, n, timeout, path, peer)) {
    throw RpcError(path, peer + " closed the connection in the middle of a message");
  }
}

void write_all(int fd, const std::string& bytes, const std::string& path, const std::string& peer) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t r = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (r < 0) {
      if (errno == EINTR) continue;
      throw RpcError(path, "writing to " + peer + ": " + std::strerror(errno));
    }
    done += static_cast<size_t>(r);
  }
}

void append(std::string* out, const void* data, size_t n) { out->append(static_cast<const char*>(data), n); }

void append_vector(std::string* out, const Vector& v, const std::string& path, const char* what) {
  if (v.size() > 255) throw RpcError(path, std::string("the ") + what + " has more than 255 elements");
  const uint8_t n = static_cast<uint8_t>(v.size());
  append(out, &n, 1);
  if (n) append(out, v.data(), sizeof(double) * n);
}

// Reads `u8 n, n doubles`; false at a clean end of stream.
bool read_vector(int fd, Vector* v, double timeout, const std::string& path, const std::string& peer) {
  uint8_t n = 0;
  if (!read_exact(fd, &n, 1, timeout, path, peer)) return false;
  v->resize(n);
  if (n) read_required(fd, v->data(), sizeof(double) * n, timeout, path, peer);
  return true;
}

class RpcEnvironmentExperiment : public Experiment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("port", "Listen port (0 = any free port, printed at start)", 31033).range(0, 65535));
    config->push_back(CRP::Obj("environment", "environment", "Environment to interface"));
    config->push_back(CRP::Double("timeout",
                                  "Seconds to wait for the client to connect and for each request (0 = "
                                  "forever, as the reference)",
                                  0.0)
                          .min(0));
  }

  void configure(Configuration& config) override {
    port_ = config.get<int>("port");
    environment_ = &config.require<Environment>("environment");
    timeout_ = config.get<double>("timeout");
  }

  // Serves one client until it closes the connection (the reference never returns). Returns an
  // empty curve.
  Vector run() override {
    Socket server(::socket(AF_INET6, SOCK_STREAM, 0));
    bool v6 = true;
    if (!server) {
      server = Socket(::socket(AF_INET, SOCK_STREAM, 0));
      v6 = false;
    }
    if (!server) throw RpcError(path(), std::string("socket: ") + std::strerror(errno));
    int yes = 1, no = 0;
    ::setsockopt(server.fd(), SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
    int bound;
    if (v6) {
      ::setsockopt(server.fd(), IPPROTO_IPV6, IPV6_V6ONLY, &no, sizeof(no));
      sockaddr_in6 a{};
      a.sin6_family = AF_INET6;
      a.sin6_addr = in6addr_any;
      a.sin6_port = htons(static_cast<uint16_t>(port_));
      bound = ::bind(server.fd(), reinterpret_cast<sockaddr*>(&a), sizeof(a));
    } else {
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_addr.s_addr = htonl(INADDR_ANY);
      a.sin_port = htons(static_cast<uint16_t>(port_));
      bound = ::bind(server.fd(), reinterpret_cast<sockaddr*>(&a), sizeof(a));
    }
    if (bound != 0 || ::listen(server.fd(), 1) != 0) {
      throw RpcError(path(), "cannot listen on port " + std::to_string(port_) + ": " + std::strerror(errno));
    }
    sockaddr_storage local{};
    socklen_t len = sizeof(local);
    ::getsockname(server.fd(), reinterpret_cast<sockaddr*>(&local), &len);
    const int port = ntohs(local.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&local)->sin6_port
                                                       : reinterpret_cast<sockaddr_in*>(&local)->sin_port);
    log::notice(path(), "listening on port " + std::to_string(port));

    if (!wait_readable(server.fd(), timeout_)) {
      throw RpcError(path(), stop_requested() ? "stopped while waiting for a client"
                                              : "no client connected within " + std::to_string(timeout_) + " s");
    }
    Socket client(::accept(server.fd(), nullptr, nullptr));
    if (!client) throw RpcError(path(), std::string("accept: ") + std::strerror(errno));
    ::setsockopt(client.fd(), IPPROTO_TCP, TCP_NODELAY, &yes, sizeof(yes));
    server.close();
    serve(client.fd());
    return Vector();
  }

 private:
  void serve(int fd) {
    const std::string peer = "the client";
    Vector action;
    Observation obs;
    std::string reply;
    bool started = false;
    int64_t steps = 0;
    while (read_vector(fd, &action, timeout_, path(), peer)) {
      double reward = 0, tau = 0;
      int terminal = 0;
      if (action.size() == 0) {
        environment_->start(0, &obs);
        started = true;
      } else {
        if (!started) throw RpcError(path(), "the client sent an action before starting an episode");
        tau = environment_->step(action, &obs, &reward, &terminal);
        ++steps;
      }
      reply.clear();
      append_vector(&reply, obs.v, path(), "observation");
      append(&reply, &reward, sizeof(double));
      const uint8_t t = static_cast<uint8_t>(terminal);
      append(&reply, &t, 1);
      append(&reply, &tau, sizeof(double));
      write_all(fd, reply, path(), peer);
    }
    log::info(path(), "client closed the connection after " + std::to_string(steps) + " steps");
  }

  int port_ = 31033;
  Environment* environment_ = nullptr;
  double timeout_ = 0;
};

GRL_REGISTER_TYPE(RpcEnvironmentExperiment, "experiment/rpc/environment", "Environment RPC server");

// The client side: an environment served by experiment/rpc/environment in another process.
class RpcEnvironment : public Environment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Str("host", "Server host name or address", "localhost"));
    config->push_back(CRP::Int("port", "Server port", 31033).range(1, 65535));
    config->push_back(CRP::Double("timeout",
                                  "Seconds to wait for the server (to accept the connection, and for each "
                                  "reply); 0 = forever",
                                  30.0)
                          .min(0));
  }

  void configure(Configuration& config) override {
    host_ = config.get<std::string>("host");
    port_ = config.get<int>("port");
    timeout_ = config.get<double>("timeout");
    peer_ = "server " + host_ + ":" + std::to_string(port_);
  }

  void start(int test, Observation* obs) override {
    if (!socket_) connect();
    action_.resize(0);
    double reward, tau;
    int terminal;
    transact(action_, obs, &reward, &terminal, &tau);
  }

  double step(const Vector& action, Observation* obs, double* reward, int* terminal) override {
    if (!socket_) throw RpcError(path(), "step before start");
    if (action.size() == 0) throw RpcError(path(), "an empty action would restart the episode");
    double tau;
    transact(action, obs, reward, terminal, &tau);
    return tau;
  }

 private:
  void connect() {
    addrinfo hints{}, *res = nullptr;
    hints.ai_socktype = SOCK_STREAM;
    const int rc = ::getaddrinfo(host_.c_str(), std::to_string(port_).c_str(), &hints, &res);
    if (rc != 0) throw ConfigError("cannot resolve host '" + host_ + "': " + ::gai_strerror(rc), path());
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_);
    std::string last_error;
    for (;;) {
      for (addrinfo* a = res; a; a = a->ai_next) {
        Socket s(::socket(a->ai_family, a->ai_socktype, a->ai_protocol));
        if (!s) continue;
        if (::connect(s.fd(), a->ai_addr, a->ai_addrlen) == 0) {
          int yes = 1;
          ::setsockopt(s.fd(), IPPROTO_TCP, TCP_NODELAY, &yes, sizeof(yes));
          socket_ = std::move(s);
          ::freeaddrinfo(res);
          return;
        }
        last_error = std::strerror(errno);
      }
      if ((timeout_ > 0 && std::chrono::steady_clock::now() >= deadline) || stop_requested()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::freeaddrinfo(res);
    throw RpcError(path(), "cannot connect to " + peer_ + ": " + last_error);
  }

  void transact(const Vector& action, Observation* obs, double* reward, int* terminal, double* tau) {
    request_.clear();
    append_vector(&request_, action, path(), "action");
    write_all(socket_.fd(), request_, path(), peer_);
    if (!read_vector(socket_.fd(), &obs->v, timeout_, path(), peer_)) {
      socket_.close();
      throw RpcError(path(), peer_ + " closed the connection");
    }
    read_required(socket_.fd(), reward, sizeof(double), timeout_, path(), peer_);
    uint8_t t = 0;
    read_required(socket_.fd(), &t, 1, timeout_, path(), peer_);
    read_required(socket_.fd(), tau, sizeof(double), timeout_, path(), peer_);
    if (t > 2) throw RpcError(path(), "terminal code " + std::to_string(t) + " from " + peer_ + " is not 0, 1 or 2");
    *terminal = t;
    obs->absorbing = t == 2;
  }

  std::string host_, peer_;
  int port_ = 31033;
  double timeout_ = 30;
  Socket socket_;
  Vector action_;
  std::string request_;
};

GRL_REGISTER_TYPE(RpcEnvironment, "environment/rpc",
                  "Environment served by experiment/rpc/environment in another process (TCP client)");

}  // namespace
}  // namespace grl
