// experiment/rpc/environment and environment/rpc: an environment served by grld in a second
// process over TCP on loopback.
#include <gtest/gtest.h>

#include "addons/interop_configs.h"
#include "addons/process_util.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/experiments/experiment.h"

namespace grl::testing {
namespace {

struct Server {
  int port = free_port();
  std::string dir;
  std::unique_ptr<Child> child;

  explicit Server(const std::string& name, double timeout = 20) : dir(temp_dir(name)) {
    write_text(dir + "/server.yaml", "experiment:\n  type: experiment/rpc/environment\n  port: " + std::to_string(port) +
                                         "\n  timeout: " + std::to_string(timeout) + "\n  environment:\n" +
                                         pendulum_yaml("    "));
    child = std::make_unique<Child>(
        std::vector<std::string>{binary_path("grld"), "-q", dir + "/server.yaml"}, dir + "/server.log");
  }
};

std::string client_yaml(int port, double timeout = 10, const std::string& i = "  ") {
  return i + "type: environment/rpc\n" + i + "host: 127.0.0.1\n" + i + "port: " + std::to_string(port) + "\n" + i +
         "timeout: " + std::to_string(timeout) + "\n";
}

// Episodes with the same learning agent, locally and through the server, are identical: the
// protocol carries the observation, reward, terminal code and step time bit for bit.
TEST(RpcEnvironment, RemoteEnvironmentLearnsExactlyLikeTheLocalOne) {
  Server server("rpc_same");
  ASSERT_TRUE(server.child->started());
  const std::string experiment =
      "experiment:\n  type: experiment/online_learning\n  trials: 4\n  environment:\n";
  const std::string agent = "  agent:\n" + sarsa_yaml("    ", "experiment/agent");
  auto remote = build(experiment + client_yaml(server.port, 10, "    ") + agent, 7);
  auto local = build(experiment + pendulum_yaml("    ") + agent, 7);
  const Vector remote_curve = remote->get<Experiment>("experiment")->run();
  const Vector local_curve = local->get<Experiment>("experiment")->run();
  ASSERT_EQ(local_curve.size(), 4);
  ASSERT_EQ(remote_curve.size(), 4);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(remote_curve[i], local_curve[i]) << "episode " << i;
  remote.reset();  // closes the connection: the server returns
  EXPECT_EQ(server.child->wait(20), 0) << server.child->output();
}

TEST(RpcEnvironment, StepsMatchTheLocalEnvironment) {
  Server server("rpc_steps");
  auto remote = build("environment:\n" + client_yaml(server.port));
  auto local = build("environment:\n" + pendulum_yaml("  "));
  Environment* r = remote->get<Environment>("environment");
  Environment* l = local->get<Environment>("environment");
  Observation ro, lo;
  r->start(0, &ro);
  l->start(0, &lo);
  ASSERT_EQ(ro.v, lo.v);
  for (int k = 0; k < 100; ++k) {
    const Vector a = Vector::Constant(1, (k % 3) - 1.0);
    double rr, lr;
    int rt, lt;
    const double rtau = r->step(a, &ro, &rr, &rt);
    const double ltau = l->step(a, &lo, &lr, &lt);
    ASSERT_EQ(ro.v, lo.v) << "step " << k;
    ASSERT_EQ(rr, lr);
    ASSERT_EQ(rt, lt);
    ASSERT_EQ(rtau, ltau);
    if (lt) break;
  }
}

TEST(RpcEnvironment, ServerKilledMidEpisodeIsAClearError) {
  Server server("rpc_kill");
  auto remote = build("environment:\n" + client_yaml(server.port, 2));
  Environment* r = remote->get<Environment>("environment");
  Observation o;
  r->start(0, &o);
  double reward;
  int terminal;
  r->step(Vector::Constant(1, 1.0), &o, &reward, &terminal);
  server.child->kill();
  server.child->wait(10);
  try {
    for (int k = 0; k < 3; ++k) r->step(Vector::Constant(1, 1.0), &o, &reward, &terminal);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("environment"), std::string::npos) << what;
    EXPECT_TRUE(what.find("closed the connection") != std::string::npos ||
                what.find("writing to") != std::string::npos)
        << what;
  }
}

TEST(RpcEnvironment, NoServerGivesAnErrorAfterTheTimeout) {
  const int port = free_port();
  auto remote = build("environment:\n" + client_yaml(port, 0.3));
  Observation o;
  try {
    remote->get<Environment>("environment")->start(0, &o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot connect to server 127.0.0.1:" + std::to_string(port)),
              std::string::npos)
        << e.what();
  }
}

TEST(RpcEnvironment, ServerWithoutClientTimesOut) {
  Server server("rpc_noclient", 0.3);
  EXPECT_NE(server.child->wait(20), 0);
  EXPECT_NE(server.child->output().find("no client connected within"), std::string::npos) << server.child->output();
}

}  // namespace
}  // namespace grl::testing
