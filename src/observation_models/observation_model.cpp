// Finite-difference linearisation shared by every observation model (algorithm facts B.11).
#include "grl/observation_models/observation_model.h"

namespace grl {

bool ObservationModel::linearize(const Observation& obs, const Vector& action, Matrix* jacobian,
                                 Vector* reward_gradient) {
  const Eigen::Index n = obs.v.size(), m = action.size();
  const double h = jacobian_step();
  jacobian->resize(n, n + m);
  if (reward_gradient) reward_gradient->resize(n + m);
  Observation in = obs, plus, minus;
  Vector a = action;
  double r_plus = 0, r_minus = 0;
  int terminal = 0;
  for (Eigen::Index j = 0; j < n + m; ++j) {
    double& x = j < n ? in.v[j] : a[j - n];
    const double x0 = x;
    x = x0 + h / 2;
    step(in, a, &plus, &r_plus, &terminal);
    x = x0 - h / 2;
    step(in, a, &minus, &r_minus, &terminal);
    x = x0;
    if (plus.v.size() != n || minus.v.size() != n) return false;
    jacobian->col(j) = (plus.v - minus.v) / h;
    if (reward_gradient) (*reward_gradient)[j] = (r_plus - r_minus) / h;
  }
  return true;
}

bool ObservationModel::reward_hessian(const Observation& obs, const Vector& action,
                                      Matrix* hessian) {
  const Eigen::Index n = obs.v.size(), m = action.size();
  const double h = jacobian_step();
  hessian->resize(n + m, n + m);
  Observation in = obs;
  Vector a = action, g_plus, g_minus;
  Matrix jacobian;
  for (Eigen::Index j = 0; j < n + m; ++j) {
    double& x = j < n ? in.v[j] : a[j - n];
    const double x0 = x;
    x = x0 + h / 2;
    if (!linearize(in, a, &jacobian, &g_plus)) return false;
    x = x0 - h / 2;
    if (!linearize(in, a, &jacobian, &g_minus)) return false;
    x = x0;
    hessian->col(j) = (g_plus - g_minus) / h;
  }
  *hessian = 0.5 * (*hessian + hessian->transpose()).eval();
  return true;
}

}  // namespace grl
