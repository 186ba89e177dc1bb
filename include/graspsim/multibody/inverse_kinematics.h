// Inverse kinematics of one chain of a robot: what the target is, what a solver reports, and the
// general iterative solver (damped least squares in DOF space, within the DOF limits) that every
// robot gets when its type has no analytic solver (ik_solver_registry.h).
#pragma once

#include <string>
#include <vector>

#include "graspsim/math/rigid_transform.h"
#include "graspsim/multibody/robot.h"

namespace graspsim::multibody {

/// Where the tool of one chain should be. The tool frame is fixed on the chain's last link:
/// X_W(tool) = CalcChainEndPose(chain) · X_EndTool. With position_only, only the tool frame's
/// origin is matched and X_WTarget's rotation is ignored.
struct IkTarget {
  int chain = 0;
  math::RigidTransform X_WTarget = math::RigidTransform::Identity();
  math::RigidTransform X_EndTool = math::RigidTransform::Identity();
  bool position_only = false;
};

struct IkOptions {
  double position_tolerance = 1e-9;     ///< m: converged when the tool origin is this close
  double orientation_tolerance = 1e-9;  ///< rad: and the rotation error angle this small
  int max_iterations = 200;             ///< per start, accepted and rejected steps alike
  /// Further starts from seeded random DOF values within the limits when a start ends in a
  /// local minimum; 0: only the state's own configuration.
  int restarts = 20;
  unsigned seed = 20261214;
  /// m per rad: how much an orientation error weighs against a position error in the least
  /// squares (not in the convergence test); 0 picks the chain's length (Σ |a| + |d|).
  double orientation_weight = 0;
};

struct IkResult {
  /// True when the tolerances are met within the DOF limits. False says "not reached": the
  /// target is out of reach or out of the limits, or the iteration found no way there; the
  /// fields below then describe the closest configuration found.
  bool converged = false;
  std::vector<double> dof_values;  ///< every DOF of the robot; DOFs off the chain unchanged
  double position_error = 0;       ///< m, tool origin to target
  double orientation_error = 0;    ///< rad, angle of the remaining rotation (0 if position only)
  int iterations = 0;              ///< summed over all starts
  std::string solver;              ///< which solver produced the result
  std::string reason;              ///< why not converged; empty when converged
};

/// Position and orientation error of the tool of `target.chain` for DOF values `dof_values`
/// (the rest of `state` as given) with the palm at X_WPalm.
void CalcIkError(const RobotModel& model, const RobotState& state,
                 const std::vector<double>& dof_values, const math::RigidTransform& X_WPalm,
                 const IkTarget& target, double* position_error, double* orientation_error);

/// Damped least squares (Levenberg–Marquardt) in the DOFs that move the chain, starting from
/// `state` clamped into the DOF limits: each step solves (JᵀJ + μ·diag)·Δ = Jᵀe on the DOFs not
/// held at a limit they would push through, and the new values are clamped to the limits; a
/// step that does not lower the error is refused and μ raised. Breakaway joints that have
/// slipped stay at their break values. Never throws for an unreachable target (converged =
/// false); throws InputError for a bad chain or a state that does not fit the model.
IkResult SolveIkByDampedLeastSquares(const RobotModel& model, const RobotState& state,
                                     const math::RigidTransform& X_WPalm, const IkTarget& target,
                                     const IkOptions& options = {});

}  // namespace graspsim::multibody
