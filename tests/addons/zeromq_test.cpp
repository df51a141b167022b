// ZeroMQ communicators and agent/environment/representation communicators. The episode tests
// use two processes on loopback: grld runs the pendulum with agent/communicator, this process
// runs environment/communicator with a learning agent.
#include <gtest/gtest.h>

#include <thread>

#include "addons/interop_configs.h"
#include "addons/process_util.h"
#include "grl/agents/agent.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/representations/representation.h"
#include "grl/communicators/communicator.h"

namespace grl::testing {
namespace {

// Every test here skips (does not fail) when the zeromq add-on is not built.
#define SKIP_WITHOUT_ZEROMQ()                                                       \
  if (Registry::instance().find("communicator/zeromq/request_reply") == nullptr) { \
    GTEST_SKIP() << "the zeromq add-on is not built (libzmq3-dev/cppzmq-dev)";     \
  }

std::string req_rep(const std::string& role, int port, double timeout, const std::string& indent) {
  const std::string address = role == "ZMQ_REP" ? "tcp://127.0.0.1:" : "tcp://127.0.0.1:";
  return indent + "type: communicator/zeromq/request_reply\n" + indent + "role: " + role + "\n" + indent +
         "addr: " + address + std::to_string(port) + "\n" + indent + "timeout: " + std::to_string(timeout) + "\n";
}

Vector vec(std::initializer_list<double> x) {
  Vector v(static_cast<Eigen::Index>(x.size()));
  Eigen::Index i = 0;
  for (double d : x) v[i++] = d;
  return v;
}

TEST(ZeromqRequestReply, CarriesVectorsOfDoublesExactly) {
  SKIP_WITHOUT_ZEROMQ();
  const int port = free_port();
  auto rep = build("server:\n" + req_rep("ZMQ_REP", port, 5, "  "));
  auto req = build("client:\n" + req_rep("ZMQ_REQ", port, 5, "  "));
  Communicator* server = rep->get<Communicator>("server");
  Communicator* client = req->get<Communicator>("client");
  const Vector question = vec({1.0 / 3.0, -0.0, 1e-300, 12345.678});
  client->send(question);
  Vector got;
  server->recv(&got);
  EXPECT_EQ(got, question);
  server->send(Vector());  // an empty message is a vector of no elements
  client->recv(&got);
  EXPECT_EQ(got.size(), 0);
}

TEST(ZeromqRequestReply, OutOfOrderUseAndTimeoutAreClearErrors) {
  SKIP_WITHOUT_ZEROMQ();
  const int port = free_port();
  auto rep = build("server:\n" + req_rep("ZMQ_REP", port, 0.2, "  "));
  Communicator* server = rep->get<Communicator>("server");
  EXPECT_THROW(server->send(vec({1})), CommunicationError);
  Vector got;
  try {
    server->recv(&got);
    FAIL() << "no timeout";
  } catch (const CommunicationError& e) {
    EXPECT_NE(std::string(e.what()).find("server: no message from tcp://127.0.0.1:" + std::to_string(port) +
                                         " within 0.2 s"),
              std::string::npos)
        << e.what();
  }
}

TEST(ZeromqRequestReply, BadRoleIsAConfigError) {
  SKIP_WITHOUT_ZEROMQ();
  const std::string error = build_error("c:\n  type: communicator/zeromq/request_reply\n  role: ZMQ_PUB\n");
  EXPECT_NE(error.find("role"), std::string::npos) << error;
}

TEST(ZeromqPubSub, SynchronisedPairExchangesMessagesBothWays) {
  SKIP_WITHOUT_ZEROMQ();
  const int a_pub = free_port(), b_pub = free_port(), sync = free_port();
  auto side = [&](const std::string& role, int pub, int sub) {
    return "c:\n  type: communicator/zeromq/pub_sub\n  role: " + role + "\n  sync: tcp://127.0.0.1:" +
           std::to_string(sync) + "\n  pub: tcp://127.0.0.1:" + std::to_string(pub) +
           "\n  sub: tcp://127.0.0.1:" + std::to_string(sub) + "\n  timeout: 5\n";
  };
  std::unique_ptr<ConfigTree> a;
  std::thread t([&] { a = build(side("ZMQ_REP", a_pub, b_pub)); });
  auto b = build(side("ZMQ_REQ", b_pub, a_pub));
  t.join();
  Communicator* ca = a->get<Communicator>("c");
  Communicator* cb = b->get<Communicator>("c");
  Vector got;
  for (int k = 0; k < 3; ++k) {
    ca->send(vec({double(k), 0.5}));
    cb->recv(&got);
    EXPECT_EQ(got, vec({double(k), 0.5}));
    cb->send(vec({-double(k)}));
    ca->recv(&got);
    EXPECT_EQ(got, vec({-double(k)}));
  }
}

// grld: the pendulum, driven by a remote agent through agent/communicator.
std::unique_ptr<Child> remote_pendulum(const std::string& name, int port, double timeout, int trials) {
  const std::string dir = temp_dir(name);
  write_text(dir + "/remote.yaml", "experiment:\n  type: experiment/online_learning\n  trials: " +
                                       std::to_string(trials) + "\n  environment:\n" + pendulum_yaml("    ") +
                                       "  agent:\n    type: agent/communicator\n    communicator:\n" +
                                       req_rep("ZMQ_REQ", port, timeout, "      "));
  return std::make_unique<Child>(std::vector<std::string>{binary_path("grld"), "-q", dir + "/remote.yaml"},
                                 dir + "/remote.log");
}

std::string communicator_environment(int port, double timeout) {
  return "environment:\n  type: environment/communicator\n  target_obs_dims: 2\n  target_action_dims: 1\n"
         "  tau: 1\n  communicator:\n" +
         req_rep("ZMQ_REP", port, timeout, "    ");
}

TEST(CommunicatorEnvironment, RemoteEnvironmentGivesTheSameEpisodeAsTheLocalOne) {
  SKIP_WITHOUT_ZEROMQ();
  const int port = free_port();
  auto remote_tree = build(communicator_environment(port, 3) + "agent:\n" + sarsa_yaml("  ", "agent"), 3);
  auto local_tree = build("environment:\n" + pendulum_yaml("  ") + "agent:\n" + sarsa_yaml("  ", "agent"), 3);
  auto peer = remote_pendulum("zmq_same", port, 10, 1);
  Environment* remote = remote_tree->get<Environment>("environment");
  Environment* local = local_tree->get<Environment>("environment");
  Agent* ra = remote_tree->get<Agent>("agent");
  Agent* la = local_tree->get<Agent>("agent");
  Observation ro, lo;
  Action ract, lact;
  remote->start(0, &ro);
  local->start(0, &lo);
  ASSERT_EQ(ro.v, lo.v);
  ra->start(ro, &ract);
  la->start(lo, &lact);
  int steps = 0, lt = 0;
  while (lt == 0) {
    ASSERT_EQ(ract.v, lact.v) << "step " << steps;
    double rr, lr;
    int rt;
    EXPECT_EQ(remote->step(ract.v, &ro, &rr, &rt), 1.0);
    local->step(lact.v, &lo, &lr, &lt);
    ++steps;
    ASSERT_EQ(ro.v, lo.v) << "step " << steps;
    ASSERT_EQ(rr, lr) << "step " << steps;
    EXPECT_EQ(rt, 0);  // agent/communicator does not know about timeouts (the message says 0)
    ra->step(1.0, ro, rr, &ract);
    la->step(1.0, lo, lr, &lact);
  }
  EXPECT_EQ(steps, 100);
  // The reply to the last step lets the remote experiment finish; after that nobody answers.
  double r;
  int t;
  EXPECT_THROW(remote->step(ract.v, &ro, &r, &t), CommunicationError);
  EXPECT_EQ(peer->wait(20), 0) << peer->output();
}

TEST(CommunicatorEnvironment, PeerKilledMidEpisodeGivesAClearErrorAfterTheTimeout) {
  SKIP_WITHOUT_ZEROMQ();
  const int port = free_port();
  auto tree = build(communicator_environment(port, 0.5));
  auto peer = remote_pendulum("zmq_kill", port, 10, 5);
  Environment* env = tree->get<Environment>("environment");
  Observation o;
  env->start(0, &o);
  double r;
  int t;
  for (int k = 0; k < 5; ++k) env->step(Vector::Constant(1, 3.0), &o, &r, &t);
  peer->kill();
  peer->wait(10);
  try {
    env->step(Vector::Constant(1, 3.0), &o, &r, &t);
    FAIL() << "no error";
  } catch (const CommunicationError& e) {
    EXPECT_NE(std::string(e.what()).find("environment/communicator: no message from"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("within 0.5 s"), std::string::npos) << e.what();
  }
}

// With converter/state_action_converter: observations are remapped from the target's layout and
// actions into it.
TEST(CommunicatorEnvironment, ConverterRemapsStatesAndActions) {
  SKIP_WITHOUT_ZEROMQ();
  const int port = free_port();
  auto tree = build(
      "environment:\n  type: environment/communicator\n  target_obs_dims: 3\n  target_action_dims: 2\n  tau: 1\n"
      "  converter:\n    type: converter/state_action_converter\n    state_in: a, b, c\n    state_out: c, a\n"
      "    action_in: u\n    action_out: v, u\n  communicator:\n" +
      req_rep("ZMQ_REP", port, 5, "    "));
  auto peer_tree = build("peer:\n" + req_rep("ZMQ_REQ", port, 5, "  "));
  Communicator* peer = peer_tree->get<Communicator>("peer");
  Environment* env = tree->get<Environment>("environment");
  Vector got;
  std::thread remote([&] {
    peer->send(vec({0, 1, 2, 3}));
    peer->recv(&got);
    EXPECT_EQ(got, vec({0, 5}));
    peer->send(vec({0, 4, 5, 6, -1.5, 2}));
    peer->recv(&got);  // the reply to the absorbing end, sent by the next start
    peer->send(vec({0, 7, 8, 9}));
  });
  Observation o;
  env->start(0, &o);
  EXPECT_EQ(o.v, vec({3, 1}));
  double r;
  int t;
  env->step(vec({5}), &o, &r, &t);
  EXPECT_EQ(o.v, vec({6, 4}));
  EXPECT_EQ(r, -1.5);
  EXPECT_EQ(t, 2);
  EXPECT_TRUE(o.absorbing);
  env->start(0, &o);
  EXPECT_EQ(o.v, vec({9, 7}));
  remote.join();
}

// A start message in the middle of an episode (the remote episode ended by a timeout) ends the
// local episode as a timeout in the last state, and becomes the next episode's start.
TEST(CommunicatorEnvironment, RemoteTimeoutEndsTheEpisodeAndStartsTheNext) {
  SKIP_WITHOUT_ZEROMQ();
  const int port = free_port();
  auto tree = build(communicator_environment(port, 5));
  auto peer_tree = build("peer:\n" + req_rep("ZMQ_REQ", port, 5, "  "));
  Communicator* peer = peer_tree->get<Communicator>("peer");
  Environment* env = tree->get<Environment>("environment");
  Vector got;
  std::thread remote([&] {
    peer->send(vec({0, 1, 2}));
    peer->recv(&got);
    peer->send(vec({0, 3, 4, -1, 0}));
    peer->recv(&got);
    peer->send(vec({0, 5, 6}));  // new episode
    peer->recv(&got);
    EXPECT_EQ(got, vec({0.5}));  // the first action of the new episode
    peer->send(vec({0, 7, 8, 10, 2}));
  });
  Observation o;
  double r;
  int t;
  env->start(0, &o);
  env->step(vec({1}), &o, &r, &t);
  EXPECT_EQ(t, 0);
  EXPECT_EQ(o.v, vec({3, 4}));
  env->step(vec({1}), &o, &r, &t);
  EXPECT_EQ(t, 1);
  EXPECT_EQ(r, 0);
  EXPECT_EQ(o.v, vec({3, 4}));
  env->start(0, &o);
  EXPECT_EQ(o.v, vec({5, 6}));
  env->step(vec({0.5}), &o, &r, &t);
  EXPECT_EQ(t, 2);
  EXPECT_EQ(r, 10);
  remote.join();
}

TEST(CommunicatorAgent, GrldStopsWithAClearErrorWhenTheRemoteAgentDisappears) {
  SKIP_WITHOUT_ZEROMQ();
  const int port = free_port();
  auto tree = build(communicator_environment(port, 5));
  auto peer = remote_pendulum("zmq_agent_gone", port, 0.5, 5);
  Observation o;
  tree->get<Environment>("environment")->start(0, &o);  // receives [test, obs]; never answers
  const int status = peer->wait(30);
  EXPECT_NE(status, 0);
  EXPECT_NE(status, -1) << "grld hangs";
  EXPECT_NE(peer->output().find("experiment/agent/communicator: no message from tcp://127.0.0.1:" +
                                std::to_string(port) + " within 0.5 s"),
            std::string::npos)
      << peer->output();
}

TEST(CommunicatorAgent, MessagesFollowTheReferenceLayout) {
  SKIP_WITHOUT_ZEROMQ();
  const int port = free_port();
  auto server = build("s:\n" + req_rep("ZMQ_REP", port, 5, "  "));
  auto agent_tree = build("agent:\n  type: agent/communicator\n  observation_dims: 2\n  action_dims: 1\n"
                          "  test: 1\n  communicator:\n" +
                          req_rep("ZMQ_REQ", port, 5, "    "));
  Communicator* s = server->get<Communicator>("s");
  Agent* agent = agent_tree->get<Agent>("agent");
  Observation o;
  o.v = vec({0.25, -4});
  Action a;
  Vector got;
  std::thread remote([&] {
    s->recv(&got);
    EXPECT_EQ(got, vec({1, 0.25, -4}));
    s->send(vec({2.5}));
    s->recv(&got);
    EXPECT_EQ(got, vec({1, 0.5, -3, -1.5, 0}));
    s->send(vec({-2.5}));
    s->recv(&got);
    EXPECT_EQ(got, vec({1, 0.75, -2, 10, 2}));
    s->send(vec({}));
  });
  agent->start(o, &a);
  EXPECT_EQ(a.v, vec({2.5}));
  o.v = vec({0.5, -3});
  agent->step(1, o, -1.5, &a);
  EXPECT_EQ(a.v, vec({-2.5}));
  o.v = vec({0.75, -2});
  agent->end(1, o, 10);
  remote.join();
}

// A remote linear representation y = w . x served by a second thread, with the store.py
// semantics: READ=0, WRITE=1, UPDATE=2, FINALIZE=3.
TEST(CommunicatorRepresentation, ReadWriteUpdateFinalizeReachTheRemoteStore) {
  SKIP_WITHOUT_ZEROMQ();
  const int port = free_port();
  auto server = build("s:\n" + req_rep("ZMQ_REP", port, 5, "  "));
  auto tree = build("r:\n  type: representation/communicator\n  inputs: 2\n  outputs: 1\n  communicator:\n" +
                    req_rep("ZMQ_REQ", port, 5, "    "));
  Communicator* s = server->get<Communicator>("s");
  Representation* rep = tree->get<Representation>("r");
  int finalized = 0;
  std::thread store([&] {
    Vector w = Vector::Zero(2), m;
    for (int k = 0; k < 5; ++k) {
      s->recv(&m);
      const int code = static_cast<int>(m[0]);
      if (code == 3) {  // FINALIZE carries no input
        ++finalized;
        s->send(Vector());
        continue;
      }
      ASSERT_GE(m.size(), 3);
      const Vector x = m.segment(1, 2);
      if (code == 0) {
        s->send(Vector::Constant(1, w.dot(x)));
        continue;
      }
      if (code == 1) w += m[4] * (m[3] - w.dot(x)) * x;
      if (code == 2) w += m[3] * x;
      s->send(Vector());
    }
  });
  Projection p;
  p.set_dense(2);
  p.dense << 1, 2;
  rep->update(p, 0.5);  // w = [0.5, 1]
  EXPECT_EQ(rep->value(p), 2.5);
  rep->write(p, vec({4.5}), 0.5);  // w += 0.5 * 2 * x = [1.5, 3]
  p.dense << 2, -1;
  Vector y;
  rep->read(p, &y);
  ASSERT_EQ(y.size(), 1);
  EXPECT_EQ(y[0], 0.0);
  rep->finalize();
  store.join();
  EXPECT_EQ(finalized, 1);
  Projection sparse;
  sparse.set_index(1);
  EXPECT_THROW(rep->value(sparse), ConfigError);
}

}  // namespace
}  // namespace grl::testing
