// grl_ros_agent: a ROS node that runs a GRL agent for a remote environment. It receives what
// agent/communicator sends ([test, obs...] to start, [test, obs..., reward, terminal] after a step;
// terminal 2 ends the episode) through the configuration's top-level `communicator` (normally
// communicator/ros) and replies the agent's actions.
//
//   grl_ros_agent [-s seed] agent.yaml [more.yaml | path=value ...]
// The configuration needs `agent` (or `experiment/agent`) and `communicator`; `steps` tau per
// step is 1 (the messages carry no step time). Runs until the communicator times out or ROS
// shuts down; exits 0 after a timeout that follows at least one episode.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "grl/agents/agent.h"
#include "grl/communicators/communicator.h"
#include "grl/core/tree.h"

int main(int argc, char** argv) {
  grl::ConfigTree::Options options;
  int first = 1;
  if (argc > 2 && std::strcmp(argv[1], "-s") == 0) {
    options.seed = std::strtoull(argv[2], nullptr, 10);
    options.seed_given = true;
    first = 3;
  }
  if (first >= argc) {
    std::cerr << "usage: grl_ros_agent [-s seed] config.yaml [more.yaml | path=value ...]\n";
    return 2;
  }
  grl::ConfigTree tree(options);
  grl::Agent* agent = nullptr;
  grl::Communicator* comm = nullptr;
  try {
    for (int i = first; i < argc; ++i) tree.load_argument(argv[i]);
    tree.instantiate();
    agent = tree.get<grl::Agent>("agent");
    if (agent == nullptr) agent = tree.get<grl::Agent>("experiment/agent");
    comm = tree.get<grl::Communicator>("communicator");
    if (agent == nullptr || comm == nullptr) {
      throw grl::ConfigError("the configuration needs a top-level 'agent' (or 'experiment/agent') and 'communicator'");
    }
  } catch (const std::exception& e) {
    std::cerr << "grl_ros_agent: error: " << e.what() << std::endl;
    return 1;
  }
  grl::Vector msg, zero;
  grl::Observation obs;
  grl::Action action;
  long episodes = 0, steps = 0;
  int dims = -1;
  bool running = false;
  try {
    for (;;) {
      comm->recv(&msg);
      if (dims < 0) dims = static_cast<int>(msg.size()) - 1;  // the first message starts an episode
      const int n = static_cast<int>(msg.size());
      if (n == dims + 1) {
        obs.v = msg.segment(1, dims);
        agent->start(obs, &action);
        running = true;
        ++episodes;
      } else if (n == dims + 3 && running) {
        obs.v = msg.segment(1, dims);
        const double reward = msg[dims + 1];
        ++steps;
        if (msg[dims + 2] == 2) {
          obs.absorbing = true;
          agent->end(1.0, obs, reward);
          running = false;
          zero.setZero(action.v.size());
          comm->send(zero);
          continue;
        }
        agent->step(1.0, obs, reward, &action);
      } else {
        throw grl::CommunicationError("grl_ros_agent", "unexpected message of " + std::to_string(n) + " numbers");
      }
      comm->send(action.v);
    }
  } catch (const grl::CommunicationError& e) {
    std::cerr << "grl_ros_agent: " << e.what() << " (after " << episodes << " episodes, " << steps << " steps)"
              << std::endl;
    return episodes > 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "grl_ros_agent: error: " << e.what() << std::endl;
    return 1;
  }
}
