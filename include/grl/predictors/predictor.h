// Predictors learn value functions (or models) from transitions.
#pragma once

#include <algorithm>
#include <vector>

#include "grl/core/configurable.h"

namespace grl {

class Importer;
class Exporter;

class Predictor : public Configurable {
 public:
  virtual void update(const Transition& transition) = 0;
  // Episode boundary (called at the start of every episode): traces are cleared here.
  virtual void finalize() {}
  // For actor-critic: updates and returns the critique (TD error) of `transition`.
  virtual double criticize(const Transition& transition) {
    update(transition);
    return 0;
  }
};

// Base of predictors with the optional `importer` (pre-training from a transition log, run at
// the start of every run) and `exporter` (writes every transition it learns from). Fields:
// observation, action, reward, next_observation, next_action; a terminal transition has a
// NaN next_action.
class LoggedPredictor : public Predictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config);
  void configure(Configuration& config) override;
  void reconfigure(const Configuration& config) override;

 protected:
  // Call at the start of update().
  void log_transition(const Transition& t);
  bool pretraining() const { return pretraining_; }

 private:
  void pretrain();

  Importer* importer_ = nullptr;
  Exporter* exporter_ = nullptr;
  bool pretraining_ = false, exporter_open_ = false;
  std::vector<Vector> row_;
};

// out = [a, b] without allocating when out already has the right size.
inline void concatenate(const Vector& a, const Vector& b, Vector* out) {
  if (out->size() != a.size() + b.size()) out->resize(a.size() + b.size());
  // Plain copies: these vectors have a few elements, and Eigen's block assignments cost more
  // than the copying itself.
  std::copy(a.data(), a.data() + a.size(), out->data());
  std::copy(b.data(), b.data() + b.size(), out->data() + a.size());
}

}  // namespace grl
