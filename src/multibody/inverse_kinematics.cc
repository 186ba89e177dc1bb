#include "graspsim/multibody/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <Eigen/Cholesky>

#include "graspsim/common/error.h"
#include "graspsim/multibody/jacobian.h"

namespace graspsim::multibody {
namespace {

InputLocation Where(const RobotModel& model) {
  return InputLocation{model.source_file, 0, "robot " + model.name};
}

void CheckTarget(const RobotModel& model, const IkTarget& target) {
  if (target.chain < 0 || target.chain >= static_cast<int>(model.chains.size()) ||
      model.chains[target.chain].links.empty())
    throw InputError(Where(model), "no chain " + std::to_string(target.chain) +
                                       " with links for inverse kinematics (robot has " +
                                       std::to_string(model.chains.size()) + " chains)");
  if (!target.X_WTarget.matrix().allFinite() || !target.X_EndTool.matrix().allFinite())
    throw InputError(Where(model), "inverse kinematics target is not finite");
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

// The error of one configuration, as the least squares sees it and as the result reports it.
struct Evaluation {
  RobotPoses poses;
  math::Vector3 p_WTool = math::Vector3::Zero();
  Eigen::VectorXd e;  // [weight · rotation vector;] position difference, world frame
  double position_error = 0;
  double orientation_error = 0;
  double cost = 0;  // |e|²
};

void Evaluate(const RobotModel& model, const RobotState& state, const math::RigidTransform& X_WPalm,
              const IkTarget& target, double weight, Evaluation* out) {
  CalcRobotPoses(model, state, X_WPalm, &out->poses);
  const math::RigidTransform X_WTool =
      CalcChainEndPose(model, out->poses, target.chain) * target.X_EndTool;
  out->p_WTool = X_WTool.translation();
  const math::Vector3 dp = target.X_WTarget.translation() - out->p_WTool;
  out->position_error = dp.norm();
  if (target.position_only) {
    out->e = dp;
    out->orientation_error = 0;
  } else {
    const math::Vector3 dr =
        RotationVector(target.X_WTarget.linear() * X_WTool.linear().transpose());
    out->e.resize(6);
    out->e << weight * dr, dp;
    out->orientation_error = dr.norm();
  }
  out->cost = out->e.squaredNorm();
}

bool Converged(const Evaluation& eval, const IkOptions& options) {
  return eval.position_error <= options.position_tolerance &&
         eval.orientation_error <= options.orientation_tolerance;
}

// The chain's length scale: how far its joints reach, for weighing rotation against position.
double ChainLength(const ChainModel& chain) {
  double length = 0;
  for (const JointModel& joint : chain.joints)
    length += std::abs(joint.a) + (joint.type == JointType::kRevolute ? std::abs(joint.d) : 0);
  return std::max(length, 1e-3);
}

struct Attempt {
  std::vector<double> dof_values;
  Evaluation eval;
  int iterations = 0;
};

// One Levenberg–Marquardt descent from `start` (already within the limits).
Attempt Descend(const RobotModel& model, const RobotState& state,
                const math::RigidTransform& X_WPalm, const IkTarget& target,
                const IkOptions& options, double weight, const std::vector<int>& active,
                const std::vector<double>& start) {
  const LinkRef end{target.chain, static_cast<int>(model.chains[target.chain].links.size()) - 1};
  const int n = static_cast<int>(active.size());
  RobotState current = state;
  current.dof_values = start;
  Attempt attempt;
  Evaluate(model, current, X_WPalm, target, weight, &attempt.eval);
  RobotState trial = current;
  Evaluation trial_eval;
  double mu = 1e-3;
  bool need_jacobian = true;
  Eigen::MatrixXd J;
  while (attempt.iterations < options.max_iterations && !Converged(attempt.eval, options)) {
    if (need_jacobian) {
      const Jacobian J6 =
          CalcDofJacobian(model, current, attempt.eval.poses, end, attempt.eval.p_WTool);
      J.resize(target.position_only ? 3 : 6, n);
      for (int k = 0; k < n; ++k) {
        if (target.position_only) {
          J.col(k) = J6.col(active[k]).tail<3>();
        } else {
          J.col(k).head<3>() = weight * J6.col(active[k]).head<3>();
          J.col(k).tail<3>() = J6.col(active[k]).tail<3>();
        }
      }
      need_jacobian = false;
    }
    // A DOF at a limit that the steepest descent would push through is held there: the
    // projected step keeps the rest of the solve free of a DOF that cannot follow.
    const Eigen::VectorXd g = J.transpose() * attempt.eval.e;
    std::vector<int> free;
    for (int k = 0; k < n; ++k) {
      const DofModel& dof = model.dofs[active[k]];
      const double x = current.dof_values[active[k]];
      const bool held = (x <= dof.min_value && g[k] < 0) || (x >= dof.max_value && g[k] > 0);
      if (!held) free.push_back(k);
    }
    if (free.empty()) break;  // every DOF pushes against a limit: a constrained minimum
    const int m = static_cast<int>(free.size());
    Eigen::MatrixXd Jf(J.rows(), m);
    for (int k = 0; k < m; ++k) Jf.col(k) = J.col(free[k]);
    Eigen::MatrixXd A = Jf.transpose() * Jf;
    const double scale = std::max(A.diagonal().maxCoeff(), 1e-300);
    // Marquardt's scaling (damping in proportion to each DOF's own curvature) keeps the step
    // independent of units (radians against metres), with a floor for a DOF that does nothing.
    for (int k = 0; k < m; ++k) A(k, k) += mu * std::max(A(k, k), 1e-12 * scale);
    const Eigen::VectorXd dx = A.ldlt().solve(Jf.transpose() * attempt.eval.e);
    trial.dof_values = current.dof_values;
    double moved = 0;
    for (int k = 0; k < m; ++k) {
      const int d = active[free[k]];
      const DofModel& dof = model.dofs[d];
      const double x =
          std::max(dof.min_value, std::min(dof.max_value, trial.dof_values[d] + dx[k]));
      moved = std::max(moved, std::abs(x - trial.dof_values[d]));
      trial.dof_values[d] = x;
    }
    ++attempt.iterations;
    if (!(moved > 1e-15)) break;  // no step left to take (NaN included)
    Evaluate(model, trial, X_WPalm, target, weight, &trial_eval);
    if (trial_eval.cost < attempt.eval.cost) {
      std::swap(current, trial);
      std::swap(attempt.eval, trial_eval);
      mu = std::max(mu / 3, 1e-12);
      need_jacobian = true;
    } else {
      mu *= 4;
      if (mu > 1e12) break;  // no descent even for a tiny step: a local minimum
    }
  }
  attempt.dof_values = current.dof_values;
  return attempt;
}

std::string Meters(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace

void CalcIkError(const RobotModel& model, const RobotState& state,
                 const std::vector<double>& dof_values, const math::RigidTransform& X_WPalm,
                 const IkTarget& target, double* position_error, double* orientation_error) {
  CheckTarget(model, target);
  RobotState configured = state;
  configured.dof_values = dof_values;
  ValidateState(model, configured);
  Evaluation eval;
  Evaluate(model, configured, X_WPalm, target, 1, &eval);
  *position_error = eval.position_error;
  *orientation_error = eval.orientation_error;
}

IkResult SolveIkByDampedLeastSquares(const RobotModel& model, const RobotState& state,
                                     const math::RigidTransform& X_WPalm, const IkTarget& target,
                                     const IkOptions& options) {
  CheckTarget(model, target);
  ValidateState(model, state);
  const ChainModel& chain = model.chains[target.chain];
  const double weight =
      options.orientation_weight > 0 ? options.orientation_weight : ChainLength(chain);

  // The DOFs that move some joint of this chain (a slipped breakaway joint moves with none).
  const Eigen::MatrixXd C = CalcCouplingMatrix(model, state);
  int first = 0;
  for (int c = 0; c < target.chain; ++c) first += static_cast<int>(model.chains[c].joints.size());
  std::vector<int> active;
  for (int d = 0; d < static_cast<int>(model.dofs.size()); ++d)
    if (!chain.joints.empty() &&
        C.block(first, d, chain.joints.size(), 1).cwiseAbs().maxCoeff() > 0)
      active.push_back(d);

  auto clamp = [&](int d, double x) {
    return std::max(model.dofs[d].min_value, std::min(model.dofs[d].max_value, x));
  };
  std::vector<double> start = state.dof_values;
  for (int d : active) start[d] = clamp(d, start[d]);

  std::mt19937_64 random(options.seed);
  Attempt best;
  int iterations = 0;
  for (int run = 0; run <= std::max(options.restarts, 0); ++run) {
    if (run > 0)
      for (int d : active) {
        std::uniform_real_distribution<double> value(model.dofs[d].min_value,
                                                     model.dofs[d].max_value);
        start[d] = clamp(d, value(random));
      }
    Attempt attempt = Descend(model, state, X_WPalm, target, options, weight, active, start);
    iterations += attempt.iterations;
    const bool better = run == 0 || attempt.eval.cost < best.eval.cost;
    if (better) best = std::move(attempt);
    if (Converged(best.eval, options)) break;
  }

  IkResult result;
  result.converged = Converged(best.eval, options);
  result.dof_values = best.dof_values;
  result.position_error = best.eval.position_error;
  result.orientation_error = best.eval.orientation_error;
  result.iterations = iterations;
  result.solver = "damped least squares";
  if (!result.converged)
    result.reason =
        "target not reached within the DOF limits: the closest configuration found "
        "is " +
        Meters(result.position_error) + " m and " + Meters(result.orientation_error) +
        " rad away (" + std::to_string(std::max(options.restarts, 0) + 1) + " starts)";
  return result;
}

}  // namespace graspsim::multibody
