// experiment/approx_test (config facts 4.4, manual H.1): supervised learning of a mapping.
//
// Draws `train_samples` inputs uniformly in [input_min, input_max] (from the experiment's own
// stream), writes the mapping's output at each into the representation through the projector
// (alpha = 1) and finalizes the representation (batch learners train there). Then, for
// `test_samples` fresh uniform inputs, writes one CSV line "in..., target..., approx..., e" to
// `file` (stdout when empty), where e = sum(target - approx). Returns the vector of errors e and
// logs the root-mean-square error.
#include <cmath>
#include <iostream>
#include <sstream>

#include "grl/core/io.h"
#include "grl/core/log.h"
#include "grl/core/text.h"
#include "grl/experiments/experiment.h"
#include "grl/policies/policy.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"

namespace grl {
namespace {

class ApproxTestExperiment : public Experiment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("train_samples", "Number of training samples", 1000));
    config->push_back(CRP::Int("test_samples", "Number of test samples", 1000).min(1));
    config->push_back(CRP::Str("file", "Output file (csv format)", ""));
    config->push_back(CRP::Vec("input_min", "Lower limit for drawing samples", Vector()));
    config->push_back(CRP::Vec("input_max", "Upper limit for drawing samples", Vector()));
    config->push_back(CRP::Obj("projector", "projector", "Projector (should match representation)"));
    config->push_back(CRP::Obj("representation", "representation", "Learned representation"));
    config->push_back(CRP::Obj("mapping", "mapping", "Function to learn"));
  }

  void configure(Configuration& config) override {
    train_ = config.get<size_t>("train_samples");
    test_ = config.get<size_t>("test_samples");
    file_ = config.get<std::string>("file");
    min_ = config.get<Vector>("input_min");
    max_ = config.get<Vector>("input_max");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    mapping_ = &config.require<Mapping>("mapping");
    if (min_.size() == 0) throw ConfigError("'input_min' is empty; give the lower sampling limits", path());
    if (max_.size() != min_.size()) {
      throw ConfigError("'input_max' has " + std::to_string(max_.size()) + " elements but 'input_min' has " +
                            std::to_string(min_.size()),
                        path());
    }
    for (Eigen::Index i = 0; i < min_.size(); ++i)
      if (!(max_[i] >= min_[i]))
        throw ConfigError("'input_max' must not be below 'input_min', found " + text::format_vector(min_) + " and " +
                              text::format_vector(max_),
                          path());
  }

  Vector run() override {
    Vector in(min_.size()), target, approx;
    Projection p;
    for (size_t s = 0; s < train_; ++s) {
      draw(&in);
      mapping_->read(in, &target);
      projector_->project(in, &p);
      representation_->write(p, target, 1.0);
    }
    representation_->finalize();

    std::ostringstream csv;
    Vector errors(static_cast<Eigen::Index>(test_));
    double squared = 0;
    for (size_t s = 0; s < test_; ++s) {
      draw(&in);
      mapping_->read(in, &target);
      projector_->project(in, &p);
      representation_->read(p, &approx);
      if (approx.size() != target.size()) {
        throw ConfigError("the representation has " + std::to_string(approx.size()) + " outputs but the mapping " +
                              std::to_string(target.size()),
                          path());
      }
      const double e = (target - approx).sum();
      errors[static_cast<Eigen::Index>(s)] = e;
      squared += e * e;
      line(csv, in);
      line(csv, target);
      line(csv, approx);
      csv << text::format_double(e) << '\n';
    }
    if (file_.empty()) {
      std::cout << csv.str() << std::flush;
    } else {
      write_file_atomically(file_, csv.str());
    }
    log::info(path(), "RMSE " + text::format_double(std::sqrt(squared / static_cast<double>(test_))) + " over " +
                          std::to_string(test_) + " test samples");
    return errors;
  }

 private:
  void draw(Vector* in) {
    for (Eigen::Index i = 0; i < in->size(); ++i) (*in)[i] = rng().uniform(min_[i], max_[i]);
  }
  static void line(std::ostringstream& os, const Vector& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) os << text::format_double(v[i]) << ", ";
  }

  size_t train_ = 1000, test_ = 1000;
  std::string file_;
  Vector min_, max_;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Mapping* mapping_ = nullptr;
};

GRL_REGISTER_TYPE(ApproxTestExperiment, "experiment/approx_test", "Approximator test experiment (supervised learning)");

}  // namespace
}  // namespace grl
