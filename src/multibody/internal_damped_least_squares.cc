#include "multibody/internal_damped_least_squares.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Cholesky>

namespace graspsim::multibody::internal {
namespace {

bool Converged(const IkResidual& residual, const DescentTolerances& tolerances) {
  return residual.position_error <= tolerances.position &&
         residual.orientation_error <= tolerances.orientation;
}

// The rotation vector (axis × angle, angle in [0, π]) of R: through the quaternion, which stays
// accurate near 0 and π where acos of the trace does not.
math::Vector3 RotationVector(const math::Matrix3& R) {
  math::Quaternion q(R);
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-300) return math::Vector3::Zero();
  return q.vec() * (2 * std::atan2(s, q.w()) / s);
}

}  // namespace

void CalcPoseResidual(const math::RigidTransform& X_WTarget, const math::RigidTransform& X_WReached,
                      double weight, bool position_only, IkResidual* residual) {
  const math::Vector3 dp = X_WTarget.translation() - X_WReached.translation();
  residual->position_error = dp.norm();
  if (position_only) {
    residual->e = dp;
    residual->orientation_error = 0;
    return;
  }
  const math::Vector3 dr = RotationVector(X_WTarget.linear() * X_WReached.linear().transpose());
  residual->e.resize(6);
  residual->e << weight * dr, dp;
  residual->orientation_error = dr.norm();
}

Descent Descend(IkProblem& problem, std::vector<double> start,
                const DescentTolerances& tolerances) {
  const int n = problem.variable_count();
  for (int k = 0; k < n; ++k)
    start[k] = std::max(problem.lower(k), std::min(problem.upper(k), start[k]));
  Descent descent;
  descent.x = std::move(start);
  problem.Evaluate(descent.x, &descent.residual);
  std::vector<double> trial;
  IkResidual trial_residual;
  double mu = 1e-3;
  bool need_jacobian = true;
  Eigen::MatrixXd J;
  while (descent.iterations < tolerances.max_iterations &&
         !Converged(descent.residual, tolerances)) {
    if (need_jacobian) {
      problem.CalcJacobian(descent.x, &J);
      need_jacobian = false;
    }
    // A variable at a bound that the steepest descent would push through is held there: the
    // projected step keeps the rest of the solve free of a variable that cannot follow.
    const Eigen::VectorXd g = J.transpose() * descent.residual.e;
    std::vector<int> free;
    for (int k = 0; k < n; ++k) {
      const double x = descent.x[k];
      const bool held = (x <= problem.lower(k) && g[k] < 0) || (x >= problem.upper(k) && g[k] > 0);
      if (!held) free.push_back(k);
    }
    if (free.empty()) break;  // every variable pushes against a bound: a constrained minimum
    const int m = static_cast<int>(free.size());
    Eigen::MatrixXd Jf(J.rows(), m);
    for (int k = 0; k < m; ++k) Jf.col(k) = J.col(free[k]);
    Eigen::MatrixXd A = Jf.transpose() * Jf;
    const double scale = std::max(A.diagonal().maxCoeff(), 1e-300);
    // Marquardt's scaling (damping in proportion to each variable's own curvature) keeps the step
    // independent of units (radians against metres), with a floor for one that does nothing.
    for (int k = 0; k < m; ++k) A(k, k) += mu * std::max(A(k, k), 1e-12 * scale);
    const Eigen::VectorXd dx = A.ldlt().solve(Jf.transpose() * descent.residual.e);
    trial = descent.x;
    double moved = 0;
    for (int k = 0; k < m; ++k) {
      const int v = free[k];
      const double x = std::max(problem.lower(v), std::min(problem.upper(v), trial[v] + dx[k]));
      moved = std::max(moved, std::abs(x - trial[v]));
      trial[v] = x;
    }
    ++descent.iterations;
    if (!(moved > 1e-15)) break;  // no step left to take (NaN included)
    problem.Evaluate(trial, &trial_residual);
    if (trial_residual.cost() < descent.residual.cost()) {
      std::swap(descent.x, trial);
      std::swap(descent.residual, trial_residual);
      mu = std::max(mu / 3, 1e-12);
      need_jacobian = true;
    } else {
      mu *= 4;
      if (mu > 1e12) break;  // no descent even for a tiny step: a local minimum
    }
  }
  descent.converged = Converged(descent.residual, tolerances);
  return descent;
}

Descent DescendWithRestarts(IkProblem& problem, const std::vector<double>& start, int restarts,
                            std::mt19937_64* random, const DescentTolerances& tolerances) {
  Descent best;
  int iterations = 0;
  std::vector<double> from = start;
  for (int run = 0; run <= std::max(restarts, 0); ++run) {
    if (run > 0)
      for (int k = 0; k < problem.variable_count(); ++k)
        from[k] =
            std::uniform_real_distribution<double>(problem.lower(k), problem.upper(k))(*random);
    Descent descent = Descend(problem, from, tolerances);
    iterations += descent.iterations;
    if (run == 0 || descent.residual.cost() < best.residual.cost()) best = std::move(descent);
    if (best.converged) break;
  }
  best.iterations = iterations;
  return best;
}

}  // namespace graspsim::multibody::internal
