// solver/ilqg (manual V.2, algorithm facts B.11): iterative LQG trajectory optimisation after
// Tassa, Mansard and Todorov, "Control-limited differential dynamic programming" (ICRA 2014).
//
// From the start observation x_0, an action sequence u_0..u_{H-1} (initially N(mean, stddev)
// clipped to the action limits) is improved for at most `iterations` iterations:
// * derivatives along the trajectory: the model's Jacobian [f_x f_u] and reward gradient by
//   central differences, the reward Hessian from the task when known; the cost is -reward, and
//   the final state x_H is charged as a running state with the last action;
// * backward pass: Q_u = l_u + f_u^T V_x, Q_uu = l_uu + f_u^T (V_xx + lambda I) f_u,
//   Q_ux = l_ux + f_u^T (V_xx + lambda I) f_x (`regularization: state`; `controls` adds lambda I
//   to Q_uu instead, `none` adds nothing); the feed-forward step k solves the box-constrained QP
//   min 1/2 k^T Q_uu k + Q_u^T k within the action limits (projected Newton), and the feedback
//   gain is K = -Q_uu,ff^-1 Q_ux,f on the free dimensions, 0 on clamped ones. A Q_uu that is not
//   positive definite raises lambda and restarts the pass;
// * forward pass with line search over alpha = 10^(-3 j/7), j = 0..7:
//   u = clip(u_k + alpha k_k + K_k (x^_k - x_k)); the first alpha with an actual to expected cost
//   reduction ratio z > 0 is accepted and lambda lowered, otherwise lambda is raised.
// lambda starts at 1 and changes by a factor 1.6 (compounding), within [1e-6, 1e10]. The
// optimisation stops when the gradient norm (mean of max |k|/(|u|+1)) is below 1e-10 with
// lambda < 1e-5, when an accepted step improves the cost by less than 1e-7 relative, or when
// lambda exceeds 1e10.
// With `continuation` (the default) the horizon is optimised in stages that double up to
// `horizon` (..., H/4, H/2, H; the first at most 16 steps), each stage's actions extended by new
// initial actions and warm-starting the next: from an initial sequence along which the system
// drifts far (the pendulum falls), a long horizon at once converges to poor local optima (a
// swing through the bottom), while the short first stage finds the regulating solution.
// `continuation: 0` optimises the full horizon from the initial sequence, as the reference.
// The result goes to the sample feedback policy (times, states, actions, gains K) and to the
// provided `trajectory` signal: one row [t, x, u, r] per step (the last row has only t and x).
// resolve() does nothing: with a model that matches the environment the feedback gains track the
// optimised trajectory.
#include <Eigen/Cholesky>
#include <cmath>

#include "grl/core/component.h"
#include "grl/core/pause.h"
#include "grl/observation_models/observation_model.h"
#include "grl/policies/sample_feedback.h"
#include "grl/signals/signal.h"
#include "grl/solvers/solver.h"

namespace grl {
namespace {

// min 1/2 x^T H x + g^T x subject to lower <= x <= upper. Returns false if H is not positive
// definite on the free dimensions. `free` marks the dimensions not at a bound; `llt` factors
// H restricted to them.
bool box_qp(const Matrix& H, const Vector& g, const Vector& lower, const Vector& upper, Vector* x,
            std::vector<bool>* free, Eigen::LLT<Matrix>* llt) {
  const Eigen::Index n = g.size();
  if (x->size() != n) *x = Vector::Zero(n);
  *x = x->cwiseMax(lower).cwiseMin(upper).eval();
  free->assign(static_cast<size_t>(n), true);
  auto value = [&](const Vector& v) { return v.dot(g) + 0.5 * v.dot(H * v); };
  double f = value(*x);
  std::vector<bool> old_free;
  bool factored = false;
  for (int iter = 0; iter < 100; ++iter) {
    const Vector grad = g + H * *x;
    old_free = *free;
    Eigen::Index nf = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const bool clamped = ((*x)[i] <= lower[i] && grad[i] > 0) || ((*x)[i] >= upper[i] && grad[i] < 0);
      (*free)[static_cast<size_t>(i)] = !clamped;
      nf += clamped ? 0 : 1;
    }
    if (nf == 0) return true;
    std::vector<Eigen::Index> idx;
    for (Eigen::Index i = 0; i < n; ++i)
      if ((*free)[static_cast<size_t>(i)]) idx.push_back(i);
    if (!factored || *free != old_free) {
      Matrix hf(nf, nf);
      for (Eigen::Index a = 0; a < nf; ++a)
        for (Eigen::Index b = 0; b < nf; ++b) hf(a, b) = H(idx[a], idx[b]);
      llt->compute(hf);
      if (llt->info() != Eigen::Success) return false;
      factored = true;
    }
    Vector gf(nf);
    for (Eigen::Index a = 0; a < nf; ++a) gf[a] = grad[idx[a]];
    if (gf.norm() < 1e-8) return true;
    // Newton step on the free dimensions, the clamped ones held.
    Vector gc = g;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!(*free)[static_cast<size_t>(i)]) gc += H.col(i) * (*x)[i];
    Vector rhs(nf);
    for (Eigen::Index a = 0; a < nf; ++a) rhs[a] = gc[idx[a]];
    const Vector sol = -llt->solve(rhs);
    Vector search = Vector::Zero(n);
    for (Eigen::Index a = 0; a < nf; ++a) search[idx[a]] = sol[a] - (*x)[idx[a]];
    const double sdotg = search.dot(grad);
    if (sdotg >= 0) return true;  // no descent left
    double step = 1;
    Vector xc = (*x + step * search).cwiseMax(lower).cwiseMin(upper);
    double fc = value(xc);
    while ((fc - f) / (step * sdotg) < 0.1) {
      step *= 0.6;
      xc = (*x + step * search).cwiseMax(lower).cwiseMin(upper);
      fc = value(xc);
      if (step < 1e-22) return true;
    }
    *x = xc;
    f = fc;
  }
  return true;
}

class IlqgSolver : public Solver {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("horizon", "Horizon", 100).min(1));
    config->push_back(CRP::Int("iterations", "Maximum number of iterations", 100));
    config->push_back(CRP::Vec("mean", "Mean of initial random action sequence (default zeros)", Vector()));
    config->push_back(CRP::Vec("stddev", "Standard deviation of initial random action sequence", Vector()));
    config->push_back(CRP::Int("continuation", "Solve successively doubled horizons up to 'horizon', each warm-started by the last (1), or the full horizon at once (0)", 1).range(0, 1));
    config->push_back(CRP::Str("regularization", "Regularization method", "state").options({"state", "controls", "none"}));
    config->push_back(CRP::Vec("action_min", "vector.action_min", "Lower limit on actions", Vector()).system());
    config->push_back(CRP::Vec("action_max", "vector.action_max", "Upper limit on actions", Vector()).system());
    config->push_back(CRP::Obj("model", "observation_model", "Observation model"));
    config->push_back(CRP::Obj("policy", "mapping/policy/sample_feedback", "Sample feedback policy to adjust"));
    config->push_back(CRP::Provided("trajectory", "signal/matrix", "Predicted trajectory"));
  }

  void configure(Configuration& config) override {
    horizon_ = config.get<int>("horizon");
    iterations_ = config.get<int>("iterations");
    umin_ = config.get<Vector>("action_min");
    umax_ = config.get<Vector>("action_max");
    m_ = umin_.size();
    if (m_ == 0) throw ConfigError("'action_min' is empty: give the action limits", path());
    if (umax_.size() != m_) throw ConfigError("'action_max' should have " + std::to_string(m_) + " elements", path());
    mean_ = fill(config.get<Vector>("mean"), "mean");
    stddev_ = fill(config.get<Vector>("stddev"), "stddev");
    continuation_ = config.get<bool>("continuation");
    const std::string reg = config.get<std::string>("regularization");
    regularization_ = reg == "state" ? 0 : reg == "controls" ? 1 : 2;
    model_ = &config.require<ObservationModel>("model");
    policy_ = &config.require<SampleFeedbackPolicy>("policy");
    trajectory_ = create_component_as<MatrixSignal>(*this, "signal/matrix", "trajectory");
    config.set("trajectory", trajectory_.get());
  }

  bool solve(const Observation& obs) override {
    n_ = obs.v.size();
    // Horizons of the continuation: ..., H/4, H/2, H (halving while above 16 steps), or just H.
    std::vector<int> horizons;
    for (int h = horizon_;; h = (h + 1) / 2) {
      horizons.insert(horizons.begin(), h);
      if (!continuation_ || h <= 16) break;
    }
    u_.clear();
    for (int H : horizons) {
      while (static_cast<int>(u_.size()) < H) {
        Vector u(m_);
        for (Eigen::Index i = 0; i < m_; ++i)
          u[i] = std::clamp(stddev_[i] > 0 ? rng().normal(mean_[i], stddev_[i]) : mean_[i], umin_[i], umax_[i]);
        u_.push_back(u);
      }
      h_ = H;
      optimize(obs);
    }
    return finish();
  }

 private:
  // Improves u_ (h_ steps) from obs.
  void optimize(const Observation& obs) {
    const int H = h_;
    x_.assign(H + 1, Vector());
    tau_.assign(H, 1.0);
    reward_.assign(H, 0.0);
    x_[0] = obs.v;
    cost_ = rollout(x_, u_, &reward_, &tau_, nullptr, nullptr, 0);
    if (!std::isfinite(cost_)) throw NumericError(path(), "the initial trajectory cannot be predicted");
    kff_.assign(H, Vector::Zero(m_));
    K_.assign(H, Matrix::Zero(m_, n_));
    double lambda = 1, dlambda = 1;
    const double factor = 1.6, lambda_min = 1e-6, lambda_max = 1e10;
    bool derivatives = true;
    iterations_done_ = 0;
    for (int it = 0; it < iterations_; ++it) {
      inner_pause_point();  // between iterations the trajectory and gains are consistent
      iterations_done_ = it + 1;
      if (derivatives && !differentiate()) throw NumericError(path(), "the model cannot be linearised along the trajectory");
      derivatives = false;
      double dv1 = 0, dv2 = 0;
      bool backward_ok = false;
      while (!backward_ok) {
        backward_ok = backward(regularization_ == 2 ? 0 : lambda, &dv1, &dv2);
        if (!backward_ok) {
          if (regularization_ == 2) return;
          dlambda = std::max(dlambda * factor, factor);
          lambda = std::max(lambda * dlambda, lambda_min);
          if (lambda > lambda_max) return;
        }
      }
      // Gradient norm.
      double gnorm = 0;
      for (int k = 0; k < H; ++k)
        gnorm += (kff_[k].cwiseAbs().array() / (u_[k].cwiseAbs().array() + 1)).maxCoeff();
      gnorm /= H;
      if (gnorm < 1e-10 && lambda < 1e-5) return;
      // Forward pass with line search.
      bool accepted = false;
      double new_cost = cost_, improvement = 0;
      for (int j = 0; j < 8 && !accepted; ++j) {
        const double alpha = std::pow(10.0, -3.0 * j / 7.0);
        xn_.assign(H + 1, Vector());
        un_ = u_;
        rn_.assign(H, 0.0);
        tn_.assign(H, 1.0);
        xn_[0] = x_[0];
        new_cost = rollout(xn_, un_, &rn_, &tn_, &kff_, &K_, alpha);
        improvement = cost_ - new_cost;
        const double expected = -alpha * (dv1 + alpha * dv2);
        const double z = expected > 0 ? improvement / expected : (improvement > 0 ? 1 : -1);
        if (std::isfinite(new_cost) && z > 0) accepted = true;
      }
      if (accepted) {
        dlambda = std::min(dlambda / factor, 1 / factor);
        lambda = lambda > lambda_min ? lambda * dlambda : 0;
        x_.swap(xn_);
        u_.swap(un_);
        reward_.swap(rn_);
        tau_.swap(tn_);
        const double old = cost_;
        cost_ = new_cost;
        derivatives = true;
        if (improvement < 1e-7 * std::max(1.0, std::fabs(old))) return;
      } else {
        dlambda = std::max(dlambda * factor, factor);
        lambda = std::max(lambda * dlambda, lambda_min);
        if (lambda > lambda_max) return;
      }
    }
    return;
  }

 private:
  Vector fill(const Vector& v, const char* name) const {
    if (v.size() == 0) return Vector::Zero(m_);
    if (v.size() == 1) return Vector::Constant(m_, v[0]);
    if (v.size() != m_) throw ConfigError(std::string("'") + name + "' should have " + std::to_string(m_) + " elements", path());
    return v;
  }

  // Simulates from x[0]; with gains, u_k = clip(u_k + alpha k_k + K_k (x^_k - x_k)) around the
  // current trajectory x_. Returns the total cost (inf if a prediction fails).
  double rollout(std::vector<Vector>& x, std::vector<Vector>& u, std::vector<double>* reward, std::vector<double>* tau,
                 const std::vector<Vector>* kff, const std::vector<Matrix>* K, double alpha) {
    double cost = 0;
    for (int k = 0; k < h_; ++k) {
      if (kff) u[k] = (u_[k] + alpha * (*kff)[k] + (*K)[k] * (x[k] - x_[k])).cwiseMax(umin_).cwiseMin(umax_);
      obs_.v = x[k];
      double r = 0;
      int terminal = 0;
      (*tau)[k] = model_->step(obs_, u[k], &next_, &r, &terminal);
      if (next_.v.size() != n_ || !std::isfinite(r)) return kInf;
      (*reward)[k] = r;
      x[k + 1] = next_.v;
      cost -= r;
    }
    // Final state: charged as a running state with the last action.
    obs_.v = x[h_];
    double r = 0;
    int terminal = 0;
    model_->step(obs_, u[h_ - 1], &next_, &r, &terminal);
    if (next_.v.size() != n_) return kInf;
    return cost - r;
  }

  bool differentiate() {
    const int H = h_;
    fx_.resize(H);
    fu_.resize(H);
    lx_.resize(H + 1);
    lu_.resize(H);
    lxx_.resize(H + 1);
    luu_.resize(H);
    lux_.resize(H);
    Matrix J, hess;
    Vector g;
    for (int k = 0; k <= H; ++k) {
      obs_.v = x_[k];
      const Vector& u = u_[std::min(k, H - 1)];
      if (!model_->linearize(obs_, u, &J, &g)) return false;
      if (!model_->reward_hessian(obs_, u, &hess)) return false;
      lx_[k] = -g.head(n_);
      lxx_[k] = -hess.topLeftCorner(n_, n_);
      if (k == H) break;
      fx_[k] = J.leftCols(n_);
      fu_[k] = J.rightCols(m_);
      lu_[k] = -g.tail(m_);
      luu_[k] = -hess.bottomRightCorner(m_, m_);
      lux_[k] = -hess.bottomLeftCorner(m_, n_);
    }
    return true;
  }

  bool backward(double lambda, double* dv1, double* dv2) {
    const int H = h_;
    Vector Vx = lx_[H];
    Matrix Vxx = lxx_[H];
    *dv1 = *dv2 = 0;
    const Matrix In = Matrix::Identity(n_, n_), Im = Matrix::Identity(m_, m_);
    std::vector<bool> free;
    Eigen::LLT<Matrix> llt;
    for (int k = H - 1; k >= 0; --k) {
      const Matrix& fx = fx_[k];
      const Matrix& fu = fu_[k];
      const Vector Qx = lx_[k] + fx.transpose() * Vx;
      const Vector Qu = lu_[k] + fu.transpose() * Vx;
      const Matrix Qxx = lxx_[k] + fx.transpose() * Vxx * fx;
      const Matrix Quu = luu_[k] + fu.transpose() * Vxx * fu;
      const Matrix Qux = lux_[k] + fu.transpose() * Vxx * fx;
      const Matrix Vreg = regularization_ == 0 ? Matrix(Vxx + lambda * In) : Vxx;
      Matrix QuuF = luu_[k] + fu.transpose() * Vreg * fu;
      const Matrix QuxF = lux_[k] + fu.transpose() * Vreg * fx;
      if (regularization_ == 1) QuuF += lambda * Im;
      QuuF = 0.5 * (QuuF + QuuF.transpose()).eval();
      Vector kk = kff_[k];
      if (!box_qp(QuuF, Qu, umin_ - u_[k], umax_ - u_[k], &kk, &free, &llt)) return false;
      Matrix Kk = Matrix::Zero(m_, n_);
      std::vector<Eigen::Index> idx;
      for (Eigen::Index i = 0; i < m_; ++i)
        if (free[static_cast<size_t>(i)]) idx.push_back(i);
      if (!idx.empty()) {
        const Eigen::Index nf = static_cast<Eigen::Index>(idx.size());
        Matrix rhs(nf, n_);
        for (Eigen::Index a = 0; a < nf; ++a) rhs.row(a) = QuxF.row(idx[a]);
        if (nf == m_) {
          // box_qp may have returned before factoring when nothing was clamped and g was ~0.
          Eigen::LLT<Matrix> full(QuuF);
          if (full.info() != Eigen::Success) return false;
          Kk = -full.solve(QuxF);
        } else {
          const Matrix sol = -llt.solve(rhs);
          for (Eigen::Index a = 0; a < nf; ++a) Kk.row(idx[a]) = sol.row(a);
        }
      }
      kff_[k] = kk;
      K_[k] = Kk;
      *dv1 += kk.dot(Qu);
      *dv2 += 0.5 * kk.dot(Quu * kk);
      Vx = Qx + Kk.transpose() * Quu * kk + Kk.transpose() * Qu + Qux.transpose() * kk;
      Vxx = Qxx + Kk.transpose() * Quu * Kk + Kk.transpose() * Qux + Qux.transpose() * Kk;
      Vxx = 0.5 * (Vxx + Vxx.transpose()).eval();
    }
    return true;
  }

  bool finish() {
    const int H = h_;
    std::vector<double> times(H);
    std::vector<Vector> states(x_.begin(), x_.begin() + H);
    double t = 0;
    for (int k = 0; k < H; ++k) {
      times[k] = t;
      t += tau_[k];
    }
    policy_->set_samples(times, states, u_, K_);
    Matrix traj = Matrix::Constant(H + 1, 1 + n_ + m_ + 1, kNaN);
    t = 0;
    for (int k = 0; k <= H; ++k) {
      traj(k, 0) = t;
      traj.block(k, 1, 1, n_) = x_[k].transpose();
      if (k < H) {
        traj.block(k, 1 + n_, 1, m_) = u_[k].transpose();
        traj(k, 1 + n_ + m_) = reward_[k];
        t += tau_[k];
      }
    }
    trajectory_->set(traj);
    return true;
  }

  bool continuation_ = true;
  int horizon_ = 100, h_ = 100, iterations_ = 100, regularization_ = 0, iterations_done_ = 0;
  Eigen::Index n_ = 0, m_ = 0;
  Vector umin_, umax_, mean_, stddev_;
  ObservationModel* model_ = nullptr;
  SampleFeedbackPolicy* policy_ = nullptr;
  std::unique_ptr<MatrixSignal> trajectory_;
  double cost_ = 0;
  std::vector<Vector> x_, u_, xn_, un_, kff_, lx_, lu_;
  std::vector<Matrix> K_, fx_, fu_, lxx_, luu_, lux_;
  std::vector<double> tau_, reward_, rn_, tn_;
  Observation obs_, next_;
};

GRL_REGISTER_TYPE(IlqgSolver, "solver/ilqg", "Iterative Linear Quadratic Gaussian trajectory optimizer",
                  "solver/policy/ilqg");

}  // namespace
}  // namespace grl
