// The Levenberg–Marquardt descent that every iterative inverse kinematics of GraspSim runs: one
// chain of one robot (inverse_kinematics.cc) or the chains of several robots mounted on each
// other (platform_kinematics.cc). The problem says what a configuration reaches; this file says
// how to walk toward the target within bounds.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include "graspsim/math/rigid_transform.h"

namespace graspsim::multibody::internal {

/// How far one configuration is from the target: the residual e that the least squares lowers
/// (rotation rows weighted against position rows) and the errors as they are reported.
struct IkResidual {
  Eigen::VectorXd e;
  double position_error = 0;     ///< m
  double orientation_error = 0;  ///< rad
  double cost() const { return e.squaredNorm(); }
};

/// The residual of a reached pose against a target: [weight · rotation vector of R_target·Rᵀ;
/// target − reached position] (position rows only with position_only), world frame.
void CalcPoseResidual(const math::RigidTransform& X_WTarget, const math::RigidTransform& X_WReached,
                      double weight, bool position_only, IkResidual* residual);

/// A pose target over bounded variables (DOF values).
class IkProblem {
 public:
  virtual ~IkProblem() = default;
  virtual int variable_count() const = 0;
  virtual double lower(int k) const = 0;
  virtual double upper(int k) const = 0;
  virtual void Evaluate(const std::vector<double>& x, IkResidual* residual) = 0;
  /// d(reached)/dx at x, in the rows and weights of IkResidual::e (so the step is J⁺e).
  virtual void CalcJacobian(const std::vector<double>& x, Eigen::MatrixXd* J) = 0;
};

struct DescentTolerances {
  double position = 1e-9;     ///< m
  double orientation = 1e-9;  ///< rad
  int max_iterations = 200;
};

struct Descent {
  std::vector<double> x;
  IkResidual residual;
  int iterations = 0;
  bool converged = false;
};

/// One descent from `start` (clamped into the bounds first): steps solve (JᵀJ + μ·diag)Δ = Jᵀe on
/// the variables not held at a bound they would push through; a step that does not lower the
/// cost is refused and μ raised.
Descent Descend(IkProblem& problem, std::vector<double> start, const DescentTolerances& tolerances);

/// Descents from `start`, then from up to `restarts` uniform random points within the bounds,
/// until one converges; the best descent, with the iterations of all.
Descent DescendWithRestarts(IkProblem& problem, const std::vector<double>& start, int restarts,
                            std::mt19937_64* random, const DescentTolerances& tolerances);

}  // namespace graspsim::multibody::internal
