// representation/parameterized/ann (algorithm facts B.11): a fully connected multi-layer
// perceptron with `hiddens` logistic-sigmoid hidden units per layer, linear outputs and a bias
// input in every layer; weights start U(-0.01, 0.01) (drawn from the object's stream on reset).
//
// Learning is in batches: write(p, target, alpha) and update(p, delta) (target = current output +
// delta) accumulate the gradient of alpha/2 |y - target|^2 by backpropagation, and finalize()
// applies one update to every weight w with gradient g summed over the n samples of the batch:
// * eta > 0: gradient descent, w -= eta g / n;
// * eta = 0: RPROP (Riedmiller and Braun 1993, the Rprop- variant): per-weight step, initially
//   0.1, times 1.2 while the gradient keeps its sign and times 0.5 when it changes sign, kept in
//   [1e-6, 50]; w -= sign(g) step;
// * eta < 0: RMSprop: m = 0.9 m + 0.1 (g/n)^2, w += eta (g/n) / sqrt(m + 1e-8).
// Inputs: a dense projection of `inputs` elements (usually projector/pre/normalizing over
// projector/identity), or an index projection, read as a sparse input vector.
//
// params() is the weights of layer 1, 2, ... each a row-major (units x (inputs + 1)) matrix
// whose last column is the bias. Save files hold the weights and the optimizer state.
#include <algorithm>
#include <cmath>

#include "grl/core/text.h"
#include "grl/representations/representation.h"
#include "saved_state.h"

namespace grl {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
constexpr char kMagic[] = "GRL-ANN-1";

class AnnRepresentation : public ParameterizedRepresentation {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    // Q functions ("value/action") read [observation, action]; everything else observations.
    const std::string dims = role == "value/action" ? "int.observation_dims+int.action_dims" : "int.observation_dims";
    config->push_back(CRP::Int("inputs", dims, "Number of input dimensions", 1).range(1, 1000000).system());
    config->push_back(CRP::Int("outputs", "Number of output dimensions", 1).range(1, 1000000));
    config->push_back(CRP::Vec("hiddens", "Number of hidden nodes per layer", Vector()));
    config->push_back(CRP::Double("eta", "Learning rate (0=RPROP, <0=RMSPROP)", 0.7).range(-1e9, 1e9));
  }

  void configure(Configuration& config) override {
    inputs_ = config.get<size_t>("inputs");
    outputs_ = config.get<size_t>("outputs");
    eta_ = config.get<double>("eta");
    const Vector hiddens = config.get<Vector>("hiddens");
    sizes_.assign(1, inputs_);
    for (Eigen::Index i = 0; i < hiddens.size(); ++i) {
      if (!(hiddens[i] >= 1) || hiddens[i] != std::floor(hiddens[i]) || hiddens[i] > 1e6)
        throw ConfigError("'hiddens' must be positive integers, found " + text::format_vector(hiddens), path());
      sizes_.push_back(static_cast<size_t>(hiddens[i]));
    }
    sizes_.push_back(outputs_);
    const size_t layers = sizes_.size() - 1;
    w_.resize(layers);
    grad_.resize(layers);
    step_.resize(layers);
    last_.resize(layers);
    ms_.resize(layers);
    act_.resize(layers + 1);
    err_.resize(layers + 1);
    size_ = 0;
    for (size_t l = 0; l < layers; ++l) {
      const Eigen::Index rows = static_cast<Eigen::Index>(sizes_[l + 1]), cols = static_cast<Eigen::Index>(sizes_[l] + 1);
      w_[l].resize(rows, cols);
      grad_[l].resize(rows, cols);
      step_[l].resize(rows, cols);
      last_[l].resize(rows, cols);
      ms_[l].resize(rows, cols);
      size_ += static_cast<size_t>(rows * cols);
    }
    for (size_t l = 0; l <= layers; ++l) {
      act_[l].setZero(static_cast<Eigen::Index>(sizes_[l]));
      err_[l].setZero(static_cast<Eigen::Index>(sizes_[l]));
    }
    target_.setZero(static_cast<Eigen::Index>(outputs_));
    initialize();
  }

  void reconfigure(const Configuration& config) override {
    const std::string action = config.get<std::string>("action", "");
    if (action == "reset") {
      initialize();
    } else if (action == "save") {
      save(saved::file_name(*this, config));
    } else if (action == "load") {
      load(saved::file_name(*this, config));
    }
  }

  size_t outputs() const override { return outputs_; }
  size_t size() const override { return size_; }

  double value(const Projection& p) const override {
    forward(p);
    return act_.back()[0];
  }

  void read(const Projection& p, Vector* result) const override {
    forward(p);
    if (result->size() != act_.back().size()) result->resize(act_.back().size());
    *result = act_.back();
  }

  void update(const Projection& p, double delta) override {
    forward(p);
    target_ = act_.back();
    target_[0] += delta;
    backward(1.0);
  }

  void update(const Projection& p, const Vector& delta) override {
    forward(p);
    target_ = act_.back();
    const Eigen::Index n = std::min(delta.size(), target_.size());
    target_.head(n) += delta.head(n);
    backward(1.0);
  }

  void write(const Projection& p, const Vector& target, double alpha) override {
    if (target.size() != static_cast<Eigen::Index>(outputs_)) {
      throw ConfigError("target has " + std::to_string(target.size()) + " elements, expected " +
                            std::to_string(outputs_) + " outputs",
                        path());
    }
    forward(p);
    target_ = target;
    backward(alpha);
  }

  void finalize() override {
    if (samples_ == 0) return;
    const double n = static_cast<double>(samples_);
    for (size_t l = 0; l < w_.size(); ++l) {
      RowMatrix& w = w_[l];
      const RowMatrix& g = grad_[l];
      if (eta_ > 0) {
        w -= (eta_ / n) * g;
      } else if (eta_ == 0) {
        for (Eigen::Index k = 0; k < w.size(); ++k) {
          const double gk = g.data()[k], prev = last_[l].data()[k];
          double& step = step_[l].data()[k];
          if (gk * prev > 0) step = std::min(step * 1.2, 50.0);
          else if (gk * prev < 0) step = std::max(step * 0.5, 1e-6);
          if (gk > 0) w.data()[k] -= step;
          else if (gk < 0) w.data()[k] += step;
          last_[l].data()[k] = gk;
        }
      } else {
        for (Eigen::Index k = 0; k < w.size(); ++k) {
          const double gk = g.data()[k] / n;
          double& m = ms_[l].data()[k];
          m = 0.9 * m + 0.1 * gk * gk;
          w.data()[k] += eta_ * gk / std::sqrt(m + 1e-8);
        }
      }
      grad_[l].setZero();
    }
    samples_ = 0;
    if (!w_.empty() && !w_.back().allFinite()) throw NumericError(path(), "the weights diverged (non-finite)");
  }

  Vector params() const override {
    Vector v(static_cast<Eigen::Index>(size_));
    Eigen::Index at = 0;
    for (const RowMatrix& w : w_) {
      v.segment(at, w.size()) = Eigen::Map<const Vector>(w.data(), w.size());
      at += w.size();
    }
    return v;
  }

  void set_params(const Vector& params) override {
    if (static_cast<size_t>(params.size()) != size_) {
      throw ConfigError("set_params: expected " + std::to_string(size_) + " parameters, got " +
                            std::to_string(params.size()),
                        path());
    }
    Eigen::Index at = 0;
    for (RowMatrix& w : w_) {
      Eigen::Map<Vector>(w.data(), w.size()) = params.segment(at, w.size());
      at += w.size();
    }
  }

 private:
  void initialize() {
    for (size_t l = 0; l < w_.size(); ++l) {
      for (Eigen::Index k = 0; k < w_[l].size(); ++k) w_[l].data()[k] = rng().uniform(-0.01, 0.01);
      grad_[l].setZero();
      step_[l].setConstant(0.1);
      last_[l].setZero();
      ms_[l].setZero();
    }
    samples_ = 0;
  }

  void input(const Projection& p) const {
    Vector& a = act_[0];
    if (p.kind == Projection::Kind::kDense) {
      if (p.dense.size() != a.size()) {
        throw ConfigError("input has " + std::to_string(p.dense.size()) + " elements, expected " +
                              std::to_string(a.size()) + " ('inputs')",
                          path());
      }
      a = p.dense;
      return;
    }
    a.setZero();
    for (size_t j = 0; j < p.indices.size(); ++j) {
      const int64_t i = p.indices[j];
      if (i == Projection::kInvalid) continue;
      if (i < 0 || i >= a.size())
        throw ConfigError("feature index " + std::to_string(i) + " is outside the inputs (" + std::to_string(a.size()) + ")", path());
      a[i] += p.weights.empty() ? 1.0 : p.weights[j];
    }
  }

  void forward(const Projection& p) const {
    input(p);
    const size_t layers = w_.size();
    for (size_t l = 0; l < layers; ++l) {
      const RowMatrix& w = w_[l];
      const Eigen::Index n = w.cols() - 1;
      Vector& z = act_[l + 1];
      z.noalias() = w.leftCols(n) * act_[l];
      z += w.col(n);
      if (l + 1 < layers) z = (1.0 + (-z.array()).exp()).inverse().matrix();
    }
  }

  // Accumulates the gradient of alpha/2 |y - target|^2 at the last forward pass.
  void backward(double alpha) {
    const size_t layers = w_.size();
    err_[layers] = alpha * (act_[layers] - target_);
    if (!err_[layers].allFinite())
      throw NumericError(path(), "update with a non-finite value; the learning diverged");
    for (size_t l = layers; l-- > 0;) {
      const Eigen::Index n = w_[l].cols() - 1;
      grad_[l].leftCols(n).noalias() += err_[l + 1] * act_[l].transpose();
      grad_[l].col(n) += err_[l + 1];
      if (l > 0) {
        err_[l].noalias() = w_[l].leftCols(n).transpose() * err_[l + 1];
        err_[l].array() *= act_[l].array() * (1.0 - act_[l].array());
      }
    }
    ++samples_;
  }

  std::string signature() const {
    std::string s;
    for (size_t n : sizes_) s += std::to_string(n) + " ";
    return s + text::format_double(eta_);
  }

  void save(const std::string& file) const {
    saved::Writer out(kMagic, *this, signature());
    out.u64(samples_);
    for (size_t l = 0; l < w_.size(); ++l) {
      for (const RowMatrix* m : {&w_[l], &grad_[l], &step_[l], &last_[l], &ms_[l]})
        for (Eigen::Index k = 0; k < m->size(); ++k) out.f64(m->data()[k]);
    }
    out.save(file);
  }

  void load(const std::string& file) {
    saved::Reader in(file, kMagic, *this, signature());
    const uint64_t samples = in.u64();
    std::vector<RowMatrix> loaded;
    for (size_t l = 0; l < w_.size(); ++l) {
      for (const RowMatrix* m : {&w_[l], &grad_[l], &step_[l], &last_[l], &ms_[l]}) {
        RowMatrix copy(m->rows(), m->cols());
        for (Eigen::Index k = 0; k < copy.size(); ++k) copy.data()[k] = in.f64();
        if (!copy.allFinite()) in.corrupt();
        loaded.push_back(std::move(copy));
      }
    }
    in.finish();
    size_t k = 0;
    for (size_t l = 0; l < w_.size(); ++l) {
      for (RowMatrix* m : {&w_[l], &grad_[l], &step_[l], &last_[l], &ms_[l]}) *m = loaded[k++];
    }
    samples_ = static_cast<size_t>(samples);
  }

  size_t inputs_ = 1, outputs_ = 1, size_ = 0, samples_ = 0;
  double eta_ = 0.7;
  std::vector<size_t> sizes_;
  std::vector<RowMatrix> w_, grad_, step_, last_, ms_;
  mutable std::vector<Vector> act_;
  std::vector<Vector> err_;
  Vector target_;
};

GRL_REGISTER_TYPE(AnnRepresentation, "representation/parameterized/ann",
                  "Parameterized artificial neural network representation");

}  // namespace
}  // namespace grl
