#include "graspsim/multibody/ik_solver_registry.h"

#include <utility>

#include "graspsim/common/error.h"
#include "graspsim/multibody/puma560_ik.h"

namespace graspsim::multibody {

IkSolverRegistry& IkSolverRegistry::Global() {
  // Built on first use, so the built-in solvers are there whatever the order of static
  // initialisation across libraries.
  static IkSolverRegistry* registry = [] {
    auto* built = new IkSolverRegistry;
    built->Register("Puma560", &SolvePuma560Ik);
    return built;
  }();
  return *registry;
}

void IkSolverRegistry::Register(const std::string& class_name, AnalyticIkSolver solver) {
  if (class_name.empty() || !solver)
    throw InputError(InputLocation{"", 0, "inverse kinematics registry"},
                     "an analytic solver needs a robot type and a function");
  std::lock_guard<std::mutex> lock(mutex_);
  solvers_[class_name] = std::move(solver);
}

void IkSolverRegistry::Unregister(const std::string& class_name) {
  std::lock_guard<std::mutex> lock(mutex_);
  solvers_.erase(class_name);
}

AnalyticIkSolver IkSolverRegistry::Find(const std::string& class_name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = solvers_.find(class_name);
  return it == solvers_.end() ? AnalyticIkSolver() : it->second;
}

IkResult SolveIk(const RobotModel& model, const RobotState& state,
                 const math::RigidTransform& X_WPalm, const IkTarget& target,
                 const IkOptions& options, const IkSolverRegistry& registry) {
  if (const AnalyticIkSolver solver = registry.Find(model.class_name))
    if (std::optional<IkResult> result = solver(model, state, X_WPalm, target, options))
      return *std::move(result);
  return SolveIkByDampedLeastSquares(model, state, X_WPalm, target, options);
}

}  // namespace graspsim::multibody
