// communicator/ros: exchanges vectors of doubles over ROS 1 topics (std_msgs/Float64MultiArray),
// so that agent/communicator and environment/communicator work with ROS nodes (docs/interop.md;
// the node grl_ros_agent runs a GRL agent on the other end).
#include <dlfcn.h>

#include <mutex>
#include <sstream>
#include <stdexcept>

#include "grl/communicators/communicator.h"
#include "ros_bridge.h"

namespace grl {
namespace {

// The bridge module's entry point, loaded on first use from the directory of the library that
// holds this code (libgrl, or a program linked with it statically). Throws std::runtime_error.
ros_bridge::OpenFn bridge() {
  static std::once_flag once;
  static ros_bridge::OpenFn entry = nullptr;
  static std::string error;
  std::call_once(once, [] {
    Dl_info info{};
    std::string dir;
    if (dladdr(reinterpret_cast<void*>(&bridge), &info) != 0 && info.dli_fname != nullptr) {
      dir = info.dli_fname;
      const size_t slash = dir.rfind('/');
      dir = slash == std::string::npos ? std::string() : dir.substr(0, slash + 1);
    }
    const std::string file = dir + ros_bridge::kModule;
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      error = "cannot load the ROS bridge " + file + ": " + (why ? why : "unknown error");
      return;
    }
    entry = reinterpret_cast<ros_bridge::OpenFn>(dlsym(handle, ros_bridge::kOpenSymbol));
    if (entry == nullptr) error = file + " has no " + ros_bridge::kOpenSymbol;
  });
  if (entry == nullptr) throw std::runtime_error(error);
  return entry;
}

class RosCommunicator : public Communicator {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Str("publish", "Topic on which sent vectors are published", "/grl/out"));
    config->push_back(CRP::Str("subscribe", "Topic from which vectors are received", "/grl/in"));
    config->push_back(CRP::Str("master", "ROS master URI (empty = ROS_MASTER_URI)", ""));
    config->push_back(CRP::Str("node", "ROS node name (made unique)", "grl"));
    config->push_back(CRP::Double("timeout", "Seconds to wait for a message or a peer (0 = forever)", 30.0).min(0));
    config->push_back(CRP::Int("wait", "Wait in configure until both topics have a peer", 1).range(0, 1));
  }

  void configure(Configuration& config) override {
    timeout_ = config.get<double>("timeout");
    pub_topic_ = config.get<std::string>("publish");
    sub_topic_ = config.get<std::string>("subscribe");
    try {
      topics_.reset(bridge()(config.get<std::string>("master"), config.get<std::string>("node"), pub_topic_,
                             sub_topic_));
    } catch (const std::runtime_error& e) {
      throw ConfigError(e.what(), path());
    }
    // Messages published before a subscriber is connected are lost: wait for the peer.
    if (config.get<bool>("wait") && !topics_->wait_for_peer(timeout_)) {
      throw ConfigError("no peer on topics " + pub_topic_ + " / " + sub_topic_ + " within " + seconds(timeout_),
                        path());
    }
  }

  void send(const Vector& message) override { topics_->publish(message.data(), static_cast<size_t>(message.size())); }

  void recv(Vector* message) override {
    bool got;
    try {
      got = topics_->receive(&buffer_, timeout_);
    } catch (const std::runtime_error& e) {
      throw CommunicationError(path(), e.what());
    }
    if (!got) {
      throw CommunicationError(path(), "no message on topic " + sub_topic_ + " within " + seconds(timeout_) +
                                           " (the peer stopped or is not running)");
    }
    message->resize(static_cast<Eigen::Index>(buffer_.size()));
    for (size_t i = 0; i < buffer_.size(); ++i) (*message)[static_cast<Eigen::Index>(i)] = buffer_[i];
  }

 private:
  static std::string seconds(double s) {
    std::ostringstream os;
    os << s << " s";
    return os.str();
  }

  double timeout_ = 30;
  std::unique_ptr<ros_bridge::TopicPair> topics_;
  std::string pub_topic_, sub_topic_;
  std::vector<double> buffer_;
};

GRL_REGISTER_TYPE(RosCommunicator, "communicator/ros",
                  "Exchanges vectors over ROS topics (std_msgs/Float64MultiArray)");

}  // namespace
}  // namespace grl
