// Coulom's multi-link swimmer in a viscous fluid (environment facts, section 11): dynamics/swimmer
// and task/swimmer/reaching.
#include <Eigen/Dense>
#include <cmath>

#include "grl/core/component.h"
#include "grl/environments/environment.h"
#include "grl/environments/regulator.h"

namespace grl {
namespace {

constexpr double kK1 = 7.5, kK2 = 0.3;  // normal and tangential viscous friction

// State [x_cm, y_cm, theta_1..theta_d, vx_cm, vy_cm, thetad_1..thetad_d, t] (absolute angles);
// actuation: d-1 joint torques. All segments have mass 1 and length 1.
class SwimmerDynamics : public Dynamics {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(
        CRP::Int("segments", "int.swimmer/segments", "Number of swimmer segments", 5).range(2, 20));
  }

  void configure(Configuration& config) override {
    d_ = config.get<int>("segments");
    const Eigen::Index d = d_;
    masses_ = Vector::Ones(d);
    lengths_ = Vector::Ones(d);
    inertia_ = (masses_.array() * lengths_.array().square() / 12).matrix();
    Matrix q = -Matrix::Identity(d, d), a = Matrix::Identity(d, d);
    for (Eigen::Index i = 0; i + 1 < d; ++i) q(i, i + 1) = a(i, i + 1) = 1;
    q.row(d - 1) = masses_.transpose();
    a(d - 1, d - 1) = 0;
    p_ = q.inverse() * a * lengths_.asDiagonal() / 2;
    Matrix u = Matrix::Identity(d, d);
    for (Eigen::Index i = 0; i + 1 < d; ++i) u(i + 1, i) = -1;
    u_ = u.leftCols(d - 1);
    g_ = p_.transpose() * masses_.asDiagonal() * p_;
    total_mass_ = masses_.sum();
    c_.resize(d);
    s_.resize(d);
    w_.resize(d);
    vx_.resize(d);
    vy_.resize(d);
    vn_.resize(d);
    vt_.resize(d);
    tmp_.resize(d);
    rhs_.resize(d);
    acc_.resize(d);
    e3_.resize(d, d);
    // Sized now so that solving never allocates; computing on the identity also sets the
    // status, which the sized constructor leaves uninitialised.
    ldlt_.compute(Matrix::Identity(d, d));
  }

  int segments() const { return d_; }
  const Matrix& p() const { return p_; }

  void eval(const Vector& x, const Vector& u, Vector* xd) const override {
    // Fixed-size kernels for the usual segment counts (no heap, unrolled loops).
    switch (d_) {
      case 3:
        return eval_fixed<3>(x, u, xd);
      case 4:
        return eval_fixed<4>(x, u, xd);
      case 5:
        return eval_fixed<5>(x, u, xd);
      default:
        return eval_dynamic(x, u, xd);
    }
  }

 private:
  // The facts' equations; D = segment count (Eigen::Dynamic for any count).
  template <int D, class Vec, class Mat, class Solver>
  void kernel(const Vector& x, const Vector& u, Vector* xd, Vec& c, Vec& s, Vec& w, Vec& vx,
              Vec& vy, Vec& vn, Vec& vt, Vec& tmp, Vec& rhs, Vec& acc, Mat& e3,
              Solver& solver) const {
    // The fixed sizes' loop bound is D itself, so that the compiler sees every element written.
    const Eigen::Index d = D == Eigen::Dynamic ? d_ : D;
    using MapM = Eigen::Map<const Eigen::Matrix<double, D, D>>;
    const MapM p(p_.data(), d, d), g(g_.data(), d, d);
    for (Eigen::Index i = 0; i < d; ++i) {
      c[i] = std::cos(x[2 + i]);
      s[i] = std::sin(x[2 + i]);
      w[i] = x[d + 4 + i];
    }
    const double vcx = x[d + 2], vcy = x[d + 3];
    tmp = -(w.array() * s.array()).matrix();
    vx.noalias() = p * tmp;
    vx.array() += vcx;
    tmp = (w.array() * c.array()).matrix();
    vy.noalias() = p * tmp;
    vy.array() += vcy;
    vn = (-s.array() * vx.array() + c.array() * vy.array()).matrix();
    vt = (c.array() * vx.array() + s.array() * vy.array()).matrix();
    const double ax = -(kK1 * vn.dot(-s) + kK2 * vt.dot(c)) / total_mass_;
    const double ay = -(kK1 * vn.dot(c) + kK2 * vt.dot(s)) / total_mass_;

    // rhs = E1 + E2 + U u, with E1 = (X diag(w) + diag(w) Y) w, X = -[s]G[c] + [c]G[s],
    // Y = -[c]G[s] + [s]G[c], and E3 = diag(I) + [s]G[s] + [c]G[c].
    for (Eigen::Index i = 0; i < d; ++i) {
      double e1 = 0, e2n = 0, e2t = 0;
      for (Eigen::Index j = 0; j < d; ++j) {
        const double gij = g(i, j);
        const double xij = -s[i] * gij * c[j] + c[i] * gij * s[j];
        const double yij = -c[i] * gij * s[j] + s[i] * gij * c[j];
        e1 += (xij * w[j] + w[i] * yij) * w[j];
        const double pji = p(j, i);  // P transpose
        e2n += (s[i] * pji * s[j] + c[i] * pji * c[j]) * lengths_[j] * vn[j];
        e2t += (-s[i] * pji * c[j] + c[i] * pji * s[j]) * lengths_[j] * vt[j];
        e3(i, j) = s[i] * gij * s[j] + c[i] * gij * c[j];
      }
      e3(i, i) += inertia_[i];
      const double li = lengths_[i];
      double torque = 0;
      if (i < d - 1) torque += u[i];
      if (i > 0) torque -= u[i - 1];
      rhs[i] = e1 - kK1 * e2n - kK1 * li * li * li * w[i] / 12 - kK2 * e2t + torque;
    }
    solver.compute(e3);
    acc = solver.solve(rhs);

    (*xd)[0] = vcx;
    (*xd)[1] = vcy;
    for (Eigen::Index i = 0; i < d; ++i) (*xd)[2 + i] = w[i];
    (*xd)[d + 2] = ax;
    (*xd)[d + 3] = ay;
    for (Eigen::Index i = 0; i < d; ++i) (*xd)[d + 4 + i] = acc[i];
    (*xd)[2 * d + 4] = 1;
  }

  template <int D>
  void eval_fixed(const Vector& x, const Vector& u, Vector* xd) const {
    using V = Eigen::Matrix<double, D, 1>;
    using M = Eigen::Matrix<double, D, D>;
    V c, s, w, vx, vy, vn, vt, tmp, rhs, acc;
    M e3;
    Eigen::LDLT<M> solver;
    kernel<D>(x, u, xd, c, s, w, vx, vy, vn, vt, tmp, rhs, acc, e3, solver);
  }

  void eval_dynamic(const Vector& x, const Vector& u, Vector* xd) const {
    kernel<Eigen::Dynamic>(x, u, xd, c_, s_, w_, vx_, vy_, vn_, vt_, tmp_, rhs_, acc_, e3_, ldlt_);
  }

  int d_ = 5;
  Vector masses_, lengths_, inertia_;
  Matrix p_, u_, g_;
  double total_mass_ = 5;
  mutable Vector c_, s_, w_, vx_, vy_, vn_, vt_, tmp_, rhs_, acc_;
  mutable Matrix e3_;
  mutable Eigen::LDLT<Matrix> ldlt_;
};

GRL_REGISTER_TYPE(SwimmerDynamics, "dynamics/swimmer", "Coulom's swimmer dynamics");

// Swim the nose to the origin. Observation: the target seen from the nose (nose frame), the
// relative joint angles, the nose velocity (nose frame) and the absolute angular rates.
class SwimmerReachingTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("timeout", "Episode timeout", 20).min(0));
    config->push_back(
        CRP::Double("randomization", "Level of start state randomization", 0).range(0, 1));
    config->push_back(
        CRP::Int("segments", "int.swimmer/segments", "Number of swimmer segments", 5).range(2, 20));
    config->push_back(CRP::Double("cx", "Distance cost weight", 1).min(0));
    config->push_back(CRP::Double("cu", "Action cost weight", 0.01).min(0));
    config->push_back(
        CRP::Int("wrap_angles", "Wrap relative joint angles into [-pi, pi]", 1).range(0, 1));
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    timeout_ = config.get<double>("timeout");
    randomization_ = config.get<double>("randomization");
    d_ = config.get<int>("segments");
    cx_ = config.get<double>("cx");
    cu_ = config.get<double>("cu");
    wrap_ = config.get<bool>("wrap_angles");
    // The nose offset from the centre of mass: row 0 of (P - I/2) (see dynamics/swimmer).
    const Eigen::Index d = d_;
    Matrix q = -Matrix::Identity(d, d), a = Matrix::Identity(d, d);
    for (Eigen::Index i = 0; i + 1 < d; ++i) q(i, i + 1) = a(i, i + 1) = 1;
    q.row(d - 1) = Vector::Ones(d).transpose();
    a(d - 1, d - 1) = 0;
    const Matrix p = q.inverse() * a / 2;
    nose_ = (p - Matrix::Identity(d, d) / 2).row(0).transpose();

    Vector max = Vector::Constant(2 * d + 3, M_PI);
    max[0] = max[1] = 20;
    max[d + 1] = max[d + 2] = 20;
    const double dmax = 40;
    provide(config, -max, max, Vector::Constant(d - 1, -5), Vector::Constant(d - 1, 5),
            -cx_ * dmax * dmax / std::sqrt(dmax * dmax + 1) - cu_ * 25 * (d - 1), 0);
  }

  void start(int test, Vector* state) override {
    const Eigen::Index d = d_;
    state->setZero(2 * d + 5);
    const double rho = test ? 0.0 : randomization_;
    for (Eigen::Index i = 0; i < state->size(); ++i)
      (*state)[i] = rng().uniform(-1, 1) * rho * M_PI;
    (*state)[2] = 0;
    for (Eigen::Index i = 0; i < d; ++i) (*state)[d + 4 + i] = 0;
    (*state)[2 * d + 4] = 0;
    const double psi = rho * rng().uniform(0, 2 * M_PI);
    (*state)[0] = 15 * std::cos(psi);
    (*state)[1] = 15 * std::sin(psi);
  }

  void observe(const Vector& s, Observation* obs, int* terminal) const override {
    const Eigen::Index d = d_;
    if (s.size() != 2 * d + 5) {
      throw NumericError(path(), "expected a " + std::to_string(2 * d + 5) + "-element state for " +
                                     std::to_string(d) + " segments, found " +
                                     std::to_string(s.size()));
    }
    double nx = s[0], ny = s[1], nvx = s[d + 2], nvy = s[d + 3];
    for (Eigen::Index j = 0; j < d; ++j) {
      const double c = std::cos(s[2 + j]), sn = std::sin(s[2 + j]), w = s[d + 4 + j];
      nx += nose_[j] * c;
      ny += nose_[j] * sn;
      nvx -= nose_[j] * w * sn;
      nvy += nose_[j] * w * c;
    }
    const double c0 = std::cos(s[2]), s0 = std::sin(s[2]);
    obs->v.resize(2 * d + 3);
    obs->v[0] = c0 * (-nx) + s0 * (-ny);
    obs->v[1] = -s0 * (-nx) + c0 * (-ny);
    for (Eigen::Index i = 0; i + 1 < d; ++i) {
      const double rel = s[3 + i] - s[2 + i];
      obs->v[2 + i] = wrap_ ? wrap_centered(rel) : rel;
    }
    obs->v[d + 1] = c0 * nvx + s0 * nvy;
    obs->v[d + 2] = -s0 * nvx + c0 * nvy;
    for (Eigen::Index i = 0; i < d; ++i) obs->v[d + 3 + i] = s[d + 4 + i];
    obs->absorbing = false;
    *terminal = s[2 * d + 4] > timeout_ ? kTimeout : kContinue;
  }

  // A state that gives `obs`: the observation is the state seen in the frame of segment 1, so
  // the state is fixed up to a rotation about the target, which changes neither the dynamics nor
  // the reward; the inverse takes theta_1 = 0 (nose at -obs[0..1], then the centre of mass and its
  // velocity from the nose offset). Used by observation_model/fixed for planning.
  bool invert(const Observation& obs, Vector* state, double time) const override {
    const Eigen::Index d = d_;
    if (obs.v.size() != 2 * d + 3) return false;
    state->setZero(2 * d + 5);
    Vector& s = *state;
    for (Eigen::Index i = 0; i + 1 < d; ++i) s[3 + i] = s[2 + i] + obs.v[2 + i];
    for (Eigen::Index i = 0; i < d; ++i) s[d + 4 + i] = obs.v[d + 3 + i];
    double x = -obs.v[0], y = -obs.v[1], vx = obs.v[d + 1], vy = obs.v[d + 2];
    for (Eigen::Index j = 0; j < d; ++j) {
      const double c = std::cos(s[2 + j]), sn = std::sin(s[2 + j]), w = s[d + 4 + j];
      x -= nose_[j] * c;
      y -= nose_[j] * sn;
      vx += nose_[j] * w * sn;
      vy -= nose_[j] * w * c;
    }
    s[0] = x;
    s[1] = y;
    s[d + 2] = vx;
    s[d + 3] = vy;
    s[2 * d + 4] = time;
    return true;
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    const double d2 = next[0] * next[0] + next[1] * next[1];
    *reward = -cx_ * d2 / std::sqrt(d2 + 1) - cu_ * a.squaredNorm();
  }

 private:
  double timeout_ = 20, randomization_ = 0, cx_ = 1, cu_ = 0.01;
  int d_ = 5;
  bool wrap_ = true;
  Vector nose_;
};

GRL_REGISTER_TYPE(SwimmerReachingTask, "task/swimmer/reaching", "Swimmer reaching task");

}  // namespace
}  // namespace grl
