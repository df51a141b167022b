// representation/llr: locally linear regression over the samples a sample projector
// (projector/sample/ann, projector/sample/ertree) returns for an input.
//
// read: with neighbour weights w_j, inputs x_j and outputs y_j,
// * order 0: the weighted mean sum_j w_j y_j / sum_j w_j;
// * order 1: weighted ridge regression of y on [x - q, 1] around the query q, over the inputs not
//   marked in `input_nominals`: beta = (A^T W A + ridge I')^-1 A^T W Y, where I' leaves the
//   intercept unregularized; the prediction is the intercept. It falls back to the weighted mean
//   when the system is singular.
// Outputs marked in `output_nominals` are the weighted vote (the stored value with the largest
// total weight) instead. Results are clamped to [output_min, output_max].
//
// write(p, target): stores the sample (p.query, target) in the projector's store (alpha is not
// used: a stored sample is exact). update(p, delta): moves the neighbours' stored outputs by
// delta w_j / sum_j w_j^2, which moves an order-0 prediction by exactly delta. finalize() lets
// the projector rebuild its search structure. The samples are the projector's state: it saves,
// loads and resets them.
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "grl/core/text.h"
#include "grl/projectors/sample.h"
#include "grl/representations/representation.h"

namespace grl {
namespace {

class LlrRepresentation : public Representation {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("ridge", "Ridge regression (Tikhonov) factor", 0.00001).range(0, 1e300));
    config->push_back(CRP::Int("order", "Order of regression model", 1).range(0, 1));
    config->push_back(CRP::Vec("input_nominals", "Vector indicating which input dimensions are nominal", Vector()));
    config->push_back(CRP::Vec("output_nominals", "Vector indicating which output dimensions are nominal", Vector()));
    config->push_back(CRP::Int("outputs", "Number of output dimensions", 1).range(1, 100000));
    config->push_back(CRP::Vec("output_min", "Lower output limit", Vector()));
    config->push_back(CRP::Vec("output_max", "Upper output limit", Vector()));
    config->push_back(CRP::Obj("projector", "projector/sample", "Projector used to generate input for this representation"));
  }

  void configure(Configuration& config) override {
    ridge_ = config.get<double>("ridge");
    order_ = config.get<int>("order");
    outputs_ = config.get<size_t>("outputs");
    projector_ = &config.require<SampleProjector>("projector");
    const size_t inputs = projector_->inputs();
    if (projector_->outputs() != 0 && projector_->outputs() != outputs_) {
      throw ConfigError("'outputs' is " + std::to_string(outputs_) + " but the projector stores samples with " +
                            std::to_string(projector_->outputs()) + " outputs",
                        path());
    }
    const Vector in_nominal = flags(config.get<Vector>("input_nominals"), inputs, "input_nominals");
    const Vector out_nominal = flags(config.get<Vector>("output_nominals"), outputs_, "output_nominals");
    regressors_.clear();
    for (size_t d = 0; d < inputs; ++d)
      if (in_nominal[static_cast<Eigen::Index>(d)] == 0) regressors_.push_back(static_cast<Eigen::Index>(d));
    nominal_.assign(outputs_, false);
    for (size_t o = 0; o < outputs_; ++o) nominal_[o] = out_nominal[static_cast<Eigen::Index>(o)] != 0;
    output_min_ = limits(config.get<Vector>("output_min"), "output_min", -kInf);
    output_max_ = limits(config.get<Vector>("output_max"), "output_max", kInf);

    const Eigen::Index m = static_cast<Eigen::Index>(regressors_.size()) + 1;
    const Eigen::Index n = static_cast<Eigen::Index>(outputs_);
    gram_.setZero(m, m);
    rhs_.setZero(m, n);
    beta_.setZero(m, n);
    a_.setZero(m);
    // Sizes the factorisation's storage now (no allocation per query); computing it on the
    // identity also sets its status, which the sized constructor leaves uninitialised.
    ldlt_.compute(Matrix::Identity(m, m));
    mean_.setZero(n);
  }

  size_t outputs() const override { return outputs_; }

  double value(const Projection& p) const override {
    predict(p);
    return result_[0];
  }

  void read(const Projection& p, Vector* result) const override {
    predict(p);
    if (result->size() != result_.size()) result->resize(result_.size());
    *result = result_;
  }

  void update(const Projection& p, double delta) override {
    if (outputs_ == 1) {
      one_[0] = delta;
      update(p, one_);
      return;
    }
    delta_.setZero(static_cast<Eigen::Index>(outputs_));
    delta_[0] = delta;
    update(p, delta_);
  }

  void update(const Projection& p, const Vector& delta) override {
    check(p);
    double norm = 0;
    for (size_t j = 0; j < p.indices.size(); ++j) norm += p.weights[j] * p.weights[j];
    if (norm <= 0) return;
    for (size_t j = 0; j < p.indices.size(); ++j) {
      Vector& y = projector_->sample_output(static_cast<size_t>(p.indices[j]));
      const Eigen::Index n = std::min(y.size(), delta.size());
      y.head(n) += delta.head(n) * (p.weights[j] / norm);
    }
  }

  void write(const Projection& p, const Vector& target, double alpha) override {
    if (p.query.size() == 0)
      throw ConfigError("the projection has no query input; representation/llr needs a projector/sample/* projector",
                        path());
    if (static_cast<size_t>(target.size()) != outputs_) {
      throw ConfigError("target has " + std::to_string(target.size()) + " elements, expected " +
                            std::to_string(outputs_) + " outputs",
                        path());
    }
    projector_->push(p.query, target);
  }

  void finalize() override { projector_->finalize(); }

 private:
  Vector flags(const Vector& v, size_t n, const char* name) const {
    if (v.size() == 0) return Vector::Zero(static_cast<Eigen::Index>(n));
    if (static_cast<size_t>(v.size()) != n) {
      throw ConfigError(std::string("'") + name + "' should have " + std::to_string(n) + " elements, found " +
                            text::format_vector(v),
                        path());
    }
    return v;
  }

  Vector limits(const Vector& v, const char* name, double fill) const {
    if (v.size() == 0) return Vector::Constant(static_cast<Eigen::Index>(outputs_), fill);
    if (v.size() == 1) return Vector::Constant(static_cast<Eigen::Index>(outputs_), v[0]);
    if (static_cast<size_t>(v.size()) != outputs_) {
      throw ConfigError(std::string("'") + name + "' should have 1 or " + std::to_string(outputs_) +
                            " elements, found " + text::format_vector(v),
                        path());
    }
    return v;
  }

  void check(const Projection& p) const {
    if (p.kind != Projection::Kind::kIndex || p.weights.size() != p.indices.size())
      throw ConfigError("representation/llr needs a weighted projection from a projector/sample/* projector", path());
    for (int64_t i : p.indices) {
      if (i < 0 || static_cast<size_t>(i) >= projector_->samples())
        throw ConfigError("sample index " + std::to_string(i) + " is not in the projector's store", path());
    }
  }

  void predict(const Projection& p) const {
    check(p);
    const Eigen::Index n = static_cast<Eigen::Index>(outputs_);
    result_.setZero(n);
    const size_t k = p.indices.size();
    double total = 0;
    mean_.setZero(n);
    for (size_t j = 0; j < k; ++j) {
      const Vector& y = projector_->sample_output(static_cast<size_t>(p.indices[j]));
      mean_ += p.weights[j] * y.head(n);
      total += p.weights[j];
    }
    if (k > 0 && total > 0) {
      mean_ /= total;
      result_ = mean_;
      if (order_ == 1 && regress(p)) result_ = beta_.row(beta_.rows() - 1).transpose();
      for (Eigen::Index o = 0; o < n; ++o)
        if (nominal_[static_cast<size_t>(o)]) result_[o] = vote(p, o);
    }
    for (Eigen::Index o = 0; o < n; ++o) result_[o] = std::clamp(result_[o], output_min_[o], output_max_[o]);
  }

  bool regress(const Projection& p) const {
    const Eigen::Index m = gram_.rows();
    const Eigen::Index n = static_cast<Eigen::Index>(outputs_);
    if (p.query.size() != static_cast<Eigen::Index>(projector_->inputs())) return false;
    gram_.setZero();
    rhs_.setZero();
    for (size_t j = 0; j < p.indices.size(); ++j) {
      const size_t i = static_cast<size_t>(p.indices[j]);
      const Vector& x = projector_->sample_input(i);
      for (Eigen::Index r = 0; r + 1 < m; ++r) a_[r] = x[regressors_[static_cast<size_t>(r)]] - p.query[regressors_[static_cast<size_t>(r)]];
      a_[m - 1] = 1;
      const double w = p.weights[j];
      gram_.selfadjointView<Eigen::Lower>().rankUpdate(a_, w);
      rhs_.noalias() += (w * a_) * projector_->sample_output(i).head(n).transpose();
    }
    for (Eigen::Index r = 0; r + 1 < m; ++r) gram_(r, r) += ridge_;
    gram_.triangularView<Eigen::StrictlyUpper>() = gram_.transpose();
    ldlt_.compute(gram_);
    if (ldlt_.info() != Eigen::Success || !ldlt_.isPositive()) return false;
    // A singular system (too few neighbours, no ridge) has a (near-)zero pivot.
    const double largest = ldlt_.vectorD().cwiseAbs().maxCoeff();
    if (!(ldlt_.vectorD().cwiseAbs().minCoeff() > 1e-12 * std::max(largest, 1e-300))) return false;
    beta_.noalias() = ldlt_.solve(rhs_);
    return beta_.allFinite();
  }

  double vote(const Projection& p, Eigen::Index o) const {
    double best = 0, best_weight = -1;
    for (size_t j = 0; j < p.indices.size(); ++j) {
      const double v = projector_->sample_output(static_cast<size_t>(p.indices[j]))[o];
      double weight = 0;
      for (size_t l = 0; l < p.indices.size(); ++l)
        if (projector_->sample_output(static_cast<size_t>(p.indices[l]))[o] == v) weight += p.weights[l];
      if (weight > best_weight) best = v, best_weight = weight;
    }
    return best;
  }

  double ridge_ = 1e-5;
  int order_ = 1;
  size_t outputs_ = 1;
  SampleProjector* projector_ = nullptr;
  std::vector<Eigen::Index> regressors_;
  std::vector<bool> nominal_;
  Vector output_min_, output_max_;
  Vector one_ = Vector::Zero(1), delta_;
  mutable Matrix gram_, rhs_, beta_;
  mutable Vector a_, mean_, result_;
  mutable Eigen::LDLT<Matrix> ldlt_;
};

GRL_REGISTER_TYPE(LlrRepresentation, "representation/llr", "Performs locally linear regression through samples");

}  // namespace
}  // namespace grl
