// A ROS 1 topic pair behind a plain interface: ROS's message headers compile only up to C++17,
// so ros_bridge.cpp is compiled as C++17 and the GRL component (C++20) sees only this header.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace grl::ros_bridge {

struct Topics;

// Throws std::runtime_error with a message for the user.
class TopicPair {
 public:
  TopicPair(const std::string& master, const std::string& node, const std::string& publish,
            const std::string& subscribe);
  ~TopicPair();
  // Waits until both topics have a peer; false after `timeout` seconds (<= 0: forever).
  bool wait_for_peer(double timeout);
  void publish(const double* data, size_t n);
  // Waits for the next message; false after `timeout` seconds (<= 0: forever).
  bool receive(std::vector<double>* out, double timeout);
  std::string master_uri() const;

 private:
  std::unique_ptr<Topics> topics_;
};

}  // namespace grl::ros_bridge
