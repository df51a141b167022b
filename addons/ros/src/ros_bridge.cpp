// C++17 side of communicator/ros: roscpp and std_msgs/Float64MultiArray, built as the module
// libgrl_ros_bridge.so (see ros_bridge.h).
#include "ros_bridge.h"

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/Float64MultiArray.h>

#include <chrono>
#include <deque>
#include <stdexcept>

namespace grl::ros_bridge {

namespace {

struct Topics {
  ros::CallbackQueue queue;
  std::unique_ptr<ros::NodeHandle> nh;
  ros::Publisher pub;
  ros::Subscriber sub;
  std::deque<std::vector<double>> inbox;  // filled by callbacks, which run in receive()
  std_msgs::Float64MultiArray out;
};

bool spin_until(Topics& t, double timeout, bool (*done)(Topics&)) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (!done(t)) {
    t.queue.callAvailable(ros::WallDuration(0.01));
    if (!ros::ok()) throw std::runtime_error("ROS is shutting down");
    if (done(t)) break;
    if (timeout > 0 && std::chrono::steady_clock::now() >= deadline) return false;
  }
  return true;
}

class RosTopicPair : public TopicPair {
 public:
  RosTopicPair(const std::string& master, const std::string& node, const std::string& publish,
               const std::string& subscribe) {
    if (!ros::isInitialized()) {
      ros::M_string remappings;
      if (!master.empty()) remappings["__master"] = master;
      ros::init(remappings, node.empty() ? "grl" : node,
                ros::init_options::NoSigintHandler | ros::init_options::AnonymousName | ros::init_options::NoRosout);
    }
    if (!ros::master::check()) {
      throw std::runtime_error("no ROS master at " + ros::master::getURI() +
                               " (start roscore, or set ROS_MASTER_URI or 'master')");
    }
    Topics& t = *topics_;
    t.nh = std::make_unique<ros::NodeHandle>();
    t.nh->setCallbackQueue(&t.queue);
    t.pub = t.nh->advertise<std_msgs::Float64MultiArray>(publish, 100);
    Topics* tp = topics_.get();
    t.sub = t.nh->subscribe<std_msgs::Float64MultiArray>(
        subscribe, 100, [tp](const std_msgs::Float64MultiArray::ConstPtr& m) { tp->inbox.push_back(m->data); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  }

  bool wait_for_peer(double timeout) override {
    return spin_until(*topics_, timeout,
                      [](Topics& t) { return t.pub.getNumSubscribers() > 0 && t.sub.getNumPublishers() > 0; });
  }

  void publish(const double* data, size_t n) override {
    topics_->out.data.assign(data, data + n);
    topics_->pub.publish(topics_->out);
  }

  bool receive(std::vector<double>* out, double timeout) override {
    if (!spin_until(*topics_, timeout, [](Topics& t) { return !t.inbox.empty(); })) return false;
    out->swap(topics_->inbox.front());
    topics_->inbox.pop_front();
    return true;
  }

  std::string master_uri() const override { return ros::master::getURI(); }

 private:
  std::unique_ptr<Topics> topics_ = std::make_unique<Topics>();
};

}  // namespace

}  // namespace grl::ros_bridge

extern "C" __attribute__((visibility("default"))) grl::ros_bridge::TopicPair* grl_ros_bridge_open(
    const std::string& master, const std::string& node, const std::string& publish, const std::string& subscribe) {
  return new grl::ros_bridge::RosTopicPair(master, node, publish, subscribe);
}
