// Which inverse kinematics a robot gets: a robot type (RobotModel::class_name, e.g. "Puma560")
// may register an analytic solver; every other robot, and every target an analytic solver
// declines, gets the iterative damped least squares (inverse_kinematics.h).
#pragma once

#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "graspsim/multibody/inverse_kinematics.h"

namespace graspsim::multibody {

/// An analytic solver: a result, or none for a target it does not solve (the caller then runs
/// the iterative solver). Like the iterative solver it reports an unreachable target through
/// IkResult::converged rather than by throwing.
using AnalyticIkSolver = std::function<std::optional<IkResult>(const RobotModel&, const RobotState&,
                                                               const math::RigidTransform& X_WPalm,
                                                               const IkTarget&, const IkOptions&)>;

class IkSolverRegistry {
 public:
  /// The registry that SolveIk uses, with the PUMA 560 closed form registered for "Puma560".
  static IkSolverRegistry& Global();

  /// Registers (or replaces) the solver of a robot type. Throws InputError for an empty name or
  /// an empty solver.
  void Register(const std::string& class_name, AnalyticIkSolver solver);
  /// Removes a type's solver, if any, so that it falls back to the iterative solver.
  void Unregister(const std::string& class_name);
  /// A copy of the type's solver, or an empty function.
  AnalyticIkSolver Find(const std::string& class_name) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, AnalyticIkSolver> solvers_;
};

/// Inverse kinematics of one chain: the analytic solver registered for the model's class_name
/// if it takes the target, else SolveIkByDampedLeastSquares.
IkResult SolveIk(const RobotModel& model, const RobotState& state,
                 const math::RigidTransform& X_WPalm, const IkTarget& target,
                 const IkOptions& options = {},
                 const IkSolverRegistry& registry = IkSolverRegistry::Global());

}  // namespace graspsim::multibody
