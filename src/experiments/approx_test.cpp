// experiment/approx_test (config facts 4.4): supervised learning of a known mapping.
//
// Draws `train_samples` inputs uniformly in [input_min, input_max], writes the mapping's output
// at each into the representation (write with rate 1, through the projector), calls finalize()
// (batch learners train there), then draws `test_samples` fresh inputs and writes one CSV line
// per test sample:
//
//   in_1, ..., in_n, target_1, ..., target_m, approx_1, ..., approx_m, e
//
// where e = sum_j (target_j - approx_j). run() returns the vector of the test errors e; the
// root-mean-square error over all outputs is logged. The random inputs come from this object's
// own stream, so a run is reproducible from the seed.
#include <cmath>
#include <iostream>
#include <sstream>

#include "grl/core/io.h"
#include "grl/core/log.h"
#include "grl/core/pause.h"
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
    config->push_back(CRP::Str("file", "Output file (csv format; empty = standard output)", ""));
    config->push_back(CRP::Vec("input_min", "Lower limit for drawing samples", Vector()));
    config->push_back(CRP::Vec("input_max", "Upper limit for drawing samples", Vector()));
    config->push_back(CRP::Obj("projector", "projector", "Projector (should match representation)"));
    config->push_back(CRP::Obj("representation", "representation", "Learned representation"));
    config->push_back(CRP::Obj("mapping", "mapping", "Function to learn"));
  }

  void configure(Configuration& config) override {
    train_samples_ = config.get<int64_t>("train_samples");
    test_samples_ = config.get<int64_t>("test_samples");
    file_ = config.get<std::string>("file");
    input_min_ = config.get<Vector>("input_min");
    input_max_ = config.get<Vector>("input_max");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    mapping_ = &config.require<Mapping>("mapping");
    if (input_min_.size() == 0) throw ConfigError("'input_min' is empty: give the input box", path());
    if (input_min_.size() != input_max_.size()) {
      throw ConfigError("'input_min' has " + std::to_string(input_min_.size()) +
                            " elements but 'input_max' has " + std::to_string(input_max_.size()),
                        path());
    }
    if ((input_max_.array() < input_min_.array()).any()) {
      throw ConfigError("'input_max' " + text::format_vector(input_max_) + " is below 'input_min' " +
                            text::format_vector(input_min_),
                        path());
    }
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("identity")) identity_ = config.get<std::string>("identity");
  }

  Vector run() override {
    const LearningScope learning;  // visualizers read the representation only at pause points
    reset(0);
    Vector x(input_min_.size()), target, approx;
    Projection p;
    for (int64_t s = 0; s < train_samples_; ++s) {
      draw(&x);
      mapping_->read(x, &target);
      projector_->project(x, &p);
      representation_->write(p, target, 1.0);
      pause_point();  // one training sample is a step
    }
    representation_->finalize();

    AtomicOutputFile out;
    if (!file_.empty()) out.open(with_identity(file_));
    Vector errors(test_samples_);
    double squared = 0;
    int64_t count = 0;
    std::ostringstream line;
    for (int64_t s = 0; s < test_samples_; ++s) {
      draw(&x);
      mapping_->read(x, &target);
      projector_->project(x, &p);
      representation_->read(p, &approx);
      if (approx.size() < target.size()) {
        throw ConfigError("the representation has " + std::to_string(approx.size()) +
                              " outputs but the mapping has " + std::to_string(target.size()),
                          path());
      }
      line.str("");
      for (Eigen::Index i = 0; i < x.size(); ++i) line << text::format_double(x[i]) << ", ";
      for (Eigen::Index i = 0; i < target.size(); ++i) line << text::format_double(target[i]) << ", ";
      for (Eigen::Index i = 0; i < target.size(); ++i) line << text::format_double(approx[i]) << ", ";
      double e = 0;
      for (Eigen::Index i = 0; i < target.size(); ++i) {
        const double d = target[i] - approx[i];
        e += d;
        squared += d * d;
        ++count;
      }
      if (!std::isfinite(e)) throw NumericError(representation_->path(), "approximation is not finite");
      errors[s] = e;
      line << text::format_double(e) << '\n';
      if (out.is_open()) {
        out.write(line.str());
      } else {
        std::cout << line.str();
      }
      pause_point();
    }
    if (out.is_open()) out.commit();
    rmse_ = count ? std::sqrt(squared / static_cast<double>(count)) : 0.0;
    log::info(path(), "RMSE over " + std::to_string(test_samples_) + " test samples: " +
                          text::format_double(rmse_));
    return errors;
  }

 private:
  // Parallel instances (experiment/multi) write "<base><identity>.csv".
  std::string with_identity(const std::string& file) const {
    if (identity_.empty()) return file;
    if (text::ends_with(file, ".csv")) return file.substr(0, file.size() - 4) + identity_ + ".csv";
    return file + identity_;
  }

  void draw(Vector* x) {
    for (Eigen::Index i = 0; i < x->size(); ++i) (*x)[i] = rng().uniform(input_min_[i], input_max_[i]);
  }

  int64_t train_samples_ = 1000, test_samples_ = 1000;
  std::string file_, identity_;
  Vector input_min_, input_max_;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Mapping* mapping_ = nullptr;
  double rmse_ = 0;
};

GRL_REGISTER_TYPE(ApproxTestExperiment, "experiment/approx_test",
                  "Approximator test experiment (supervised learning)");

}  // namespace
}  // namespace grl
