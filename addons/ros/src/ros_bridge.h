// A ROS 1 topic pair behind a plain interface. ROS's message headers compile only up to C++17,
// so ros_bridge.cpp is compiled as C++17, and the GRL component (C++20) sees only this header.
// The bridge is a module of its own (libgrl_ros_bridge.so, next to libgrl), loaded the first
// time a communicator/ros is configured: programs that do not talk to ROS do not load roscpp
// and its two dozen libraries at start-up.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace grl::ros_bridge {

// Throws std::runtime_error with a message for the user.
class TopicPair {
 public:
  virtual ~TopicPair() = default;
  // Waits until both topics have a peer; false after `timeout` seconds (<= 0: forever).
  virtual bool wait_for_peer(double timeout) = 0;
  virtual void publish(const double* data, size_t n) = 0;
  // Waits for the next message; false after `timeout` seconds (<= 0: forever).
  virtual bool receive(std::vector<double>* out, double timeout) = 0;
  virtual std::string master_uri() const = 0;
};

// The module's entry point: a new topic pair (the caller owns it). Throws std::runtime_error.
using OpenFn = TopicPair* (*)(const std::string& master, const std::string& node,
                              const std::string& publish, const std::string& subscribe);
constexpr const char* kModule = "libgrl_ros_bridge.so";
constexpr const char* kOpenSymbol = "grl_ros_bridge_open";

}  // namespace grl::ros_bridge
