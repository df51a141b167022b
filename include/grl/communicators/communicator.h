// Communicators: exchange vectors of doubles with another process (manual appendix C).
//
// A message is a vector of native doubles, nothing else (config facts 5.3). Implementations:
// communicator/zeromq/pub_sub and communicator/zeromq/request_reply (addons/zeromq).
#pragma once

#include "grl/core/configurable.h"

namespace grl {

// The peer did not answer in time, went away, or sent something that is not a vector of doubles.
class CommunicationError : public Error {
 public:
  CommunicationError(const std::string& path, const std::string& what)
      : Error(path + ": " + what), detail_(what) {}
  // The message without the object path.
  const std::string& detail() const { return detail_; }

 private:
  std::string detail_;
};

class Communicator : public Configurable {
 public:
  virtual void send(const Vector& message) = 0;
  // Waits for the next message (at most the communicator's timeout; CommunicationError then).
  virtual void recv(Vector* message) = 0;
};

}  // namespace grl
