// predictor/multi: passes every transition and episode boundary on to two predictors (e.g. a
// value function and a model learned from the same experience). As a critic it returns the
// critique of predictor1.
#include "grl/predictors/predictor.h"

namespace grl {
namespace {

class MultiPredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Obj("predictor1", "predictor", "First downstream predictor"));
    config->push_back(CRP::Obj("predictor2", "predictor", "Second downstream predictor"));
  }

  void configure(Configuration& config) override {
    predictor1_ = &config.require<Predictor>("predictor1");
    predictor2_ = &config.require<Predictor>("predictor2");
    if (predictor1_ == predictor2_)
      throw ConfigError("predictor1 and predictor2 are the same object; it would learn twice",
                        path());
    LoggedPredictor::configure(config);
  }

  void update(const Transition& t) override { criticize(t); }

  double criticize(const Transition& t) override {
    log_transition(t);
    const double critique = predictor1_->criticize(t);
    predictor2_->update(t);
    return critique;
  }

  void finalize() override {
    predictor1_->finalize();
    predictor2_->finalize();
  }

 private:
  Predictor* predictor1_ = nullptr;
  Predictor* predictor2_ = nullptr;
};

GRL_REGISTER_TYPE(MultiPredictor, "predictor/multi", "Updates multiple predictors");

}  // namespace
}  // namespace grl
