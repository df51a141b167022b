// Mappings that are not policies:
//   mapping/represented   a representation read through a projector
//   mapping/value         the expected value of a value-based policy at the input observation
//   mapping/timeline      a table imported from a file with time as the first column; reading at
//                         time t gives the row with the largest time <= t (zero-order hold; the
//                         first row before it starts)
//   mapping/displacement  the change of observation an observation model predicts when the policy
//                         acts: s' - s (zeros when the model cannot predict)
#include <algorithm>

#include "grl/environments/observation_model.h"
#include "grl/misc/exporter.h"
#include "grl/policies/policy.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"

namespace grl {
namespace {

class RepresentedMapping : public Mapping {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("projector", "projector", "Projects inputs onto representation space"));
    config->push_back(CRP::Obj("representation", "representation", "Representation"));
  }

  void configure(Configuration& config) override {
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
  }

  double read(const Vector& input, Vector* result) override {
    projector_->project(input, &projection_);
    representation_->read(projection_, result);
    return result->size() ? (*result)[0] : 0.0;
  }

 private:
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Projection projection_;
};

GRL_REGISTER_TYPE(RepresentedMapping, "mapping/represented", "A mapping that internally uses a representation");

class ValueMapping : public Mapping {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("policy", "mapping/policy/value", "Value based policy"));
  }

  void configure(Configuration& config) override { policy_ = &config.require<ValuePolicy>("policy"); }

  double read(const Vector& input, Vector* result) override {
    obs_.v = input;
    if (result->size() != 1) result->resize(1);
    (*result)[0] = policy_->value(obs_);
    return (*result)[0];
  }

 private:
  ValuePolicy* policy_ = nullptr;
  Observation obs_;
};

GRL_REGISTER_TYPE(ValueMapping, "mapping/value", "Mapping that returns the expected value of a value-based policy");

class TimelineMapping : public Mapping {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("importer", "importer.dynamic", "Importer with time as the first column"));
  }

  void configure(Configuration& config) override {
    importer_ = &config.require<Importer>("importer");
    importer_->init({});
    load();
  }

  double read(const Vector& input, Vector* result) override {
    if (input.size() < 1) throw ConfigError("mapping/timeline needs the time as its input", path());
    const double t = input[0];
    // First row with time > t, then step back one.
    auto it = std::upper_bound(times_.begin(), times_.end(), t);
    size_t row = it == times_.begin() ? 0 : static_cast<size_t>(it - times_.begin()) - 1;
    *result = rows_[row];
    return result->size() ? (*result)[0] : 0.0;
  }

 private:
  void load() {
    importer_->open();
    std::vector<Vector> fields;
    while (importer_->read(&fields)) {
      Eigen::Index n = 0;
      for (const Vector& f : fields) n += f.size();
      if (n < 1) continue;
      Vector row(n);
      Eigen::Index at = 0;
      for (const Vector& f : fields) {
        row.segment(at, f.size()) = f;
        at += f.size();
      }
      if (!times_.empty() && row[0] < times_.back()) {
        throw ConfigError("the timeline's times must not decrease (" + std::to_string(row[0]) + " after " +
                              std::to_string(times_.back()) + ")",
                          path());
      }
      times_.push_back(row[0]);
      rows_.push_back(row.tail(n - 1));
    }
    if (rows_.empty()) throw ConfigError("the timeline file has no rows", path());
  }

  Importer* importer_ = nullptr;
  std::vector<double> times_;
  std::vector<Vector> rows_;
};

GRL_REGISTER_TYPE(TimelineMapping, "mapping/timeline", "Imported timeline mapping");

class DisplacementMapping : public Mapping {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("policy", "mapping/policy", "Policy for which displacement is calculated"));
    config->push_back(CRP::Obj("model", "observation_model", "Observation model on which policy acts"));
  }

  void configure(Configuration& config) override {
    policy_ = &config.require<Policy>("policy");
    model_ = &config.require<ObservationModel>("model");
  }

  double read(const Vector& input, Vector* result) override {
    obs_.v = input;
    policy_->act(1.0, obs_, &action_);
    double reward = 0;
    int terminal = 0;
    model_->step(obs_, action_.v, &next_, &reward, &terminal);
    if (next_.v.size() == input.size()) {
      *result = next_.v - input;
    } else {
      result->setZero(input.size());
    }
    return result->size() ? (*result)[0] : 0.0;
  }

 private:
  Policy* policy_ = nullptr;
  ObservationModel* model_ = nullptr;
  Observation obs_, next_;
  Action action_;
};

GRL_REGISTER_TYPE(DisplacementMapping, "mapping/displacement",
                  "Mapping that returns the state displacement effected by a policy");

}  // namespace
}  // namespace grl
