// solver/lqr (manual V.3, algorithm facts B.11): the linear quadratic regulator of a model
// linearised around an operating point.
//
// [A B] is the Jacobian of the one-control-step map at (operating_state, operating_action),
// Q = -(state block) and R = -(action block) of the reward Hessian. The discrete algebraic Riccati
// equation is solved for X (riccati.h) and the gain L = (B^T X B + R)^-1 B^T X A is written to the
// state feedback policy, u = u_ff + L (x0 - x), clipped by the policy. The feed-forward action u_ff
// keeps the operating state in place: 10 fixed-point iterations
// u <- B^+ ((x0 - f(x0, u)) + B u) from u = operating_action (least squares by SVD).
//
// The solution is computed at configuration time (when the model can already predict) and on
// every solve().
#include <Eigen/SVD>

#include "grl/core/text.h"
#include "grl/observation_models/observation_model.h"
#include "grl/policies/policy.h"
#include "grl/solvers/solver.h"
#include "riccati.h"

namespace grl {
namespace {

class LqrSolver : public Solver {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("operating_state", "Operating state around which to linearize", Vector()));
    config->push_back(CRP::Vec("operating_action", "Operating action around which to linearize", Vector()));
    config->push_back(CRP::Obj("model", "observation_model", "Observation model"));
    config->push_back(CRP::Obj("policy", "mapping/policy/parameterized/state_feedback",
                               "State feedback policy to adjust"));
  }

  void configure(Configuration& config) override {
    x0_.v = config.get<Vector>("operating_state");
    u0_ = config.get<Vector>("operating_action");
    if (x0_.v.size() == 0) throw ConfigError("'operating_state' is empty", path());
    if (u0_.size() == 0) throw ConfigError("'operating_action' is empty", path());
    model_ = &config.require<ObservationModel>("model");
    policy_ = &config.require<StateFeedbackPolicy>("policy");
    compute();
  }

  bool solve(const Observation& obs) override {
    if (!compute()) throw NumericError(path(), "no LQR solution at " + text::format_vector(x0_.v));
    return true;
  }

  // The last solution (for tests and reports).
  const Matrix& gains() const { return gain_; }

 private:
  bool compute() {
    const Eigen::Index n = x0_.v.size(), m = u0_.size();
    Matrix J, H;
    if (!model_->linearize(x0_, u0_, &J) || J.rows() != n) return false;
    if (!model_->reward_hessian(x0_, u0_, &H) || H.rows() != n + m) return false;
    const Matrix A = J.leftCols(n), B = J.rightCols(m);
    const Matrix Q = -H.topLeftCorner(n, n), R = -H.bottomRightCorner(m, m);
    Matrix X;
    if (!riccati::solve_dare(A, B, Q, R, &X)) return false;
    gain_ = riccati::gain(A, B, R, X);
    if (!gain_.allFinite()) return false;

    // Feed-forward action that holds the operating state.
    Vector u = u0_;
    Observation next;
    double reward = 0;
    int terminal = 0;
    Eigen::JacobiSVD<Matrix> svd(B, Eigen::ComputeThinU | Eigen::ComputeThinV);
    for (int it = 0; it < 10; ++it) {
      model_->step(x0_, u, &next, &reward, &terminal);
      if (next.v.size() != n) return false;
      const Vector rhs = (x0_.v - next.v) + B * u;
      u = svd.solve(rhs);
    }
    if (!u.allFinite()) return false;
    policy_->set_operating_point(x0_.v, u, gain_);
    return true;
  }

  Observation x0_;
  Vector u0_;
  Matrix gain_;
  ObservationModel* model_ = nullptr;
  StateFeedbackPolicy* policy_ = nullptr;
};

GRL_REGISTER_TYPE(LqrSolver, "solver/lqr", "Linear Quadratic Regulator solver", "solver/policy/lqr");

}  // namespace
}  // namespace grl
