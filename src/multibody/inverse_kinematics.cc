#include "graspsim/multibody/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "graspsim/common/error.h"
#include "graspsim/multibody/jacobian.h"
#include "multibody/internal_damped_least_squares.h"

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

// A configuration's poses and its error, as the least squares sees it and as results report it.
struct Evaluation {
  RobotPoses poses;
  math::Vector3 p_WTool = math::Vector3::Zero();
  internal::IkResidual residual;
};

void Evaluate(const RobotModel& model, const RobotState& state, const math::RigidTransform& X_WPalm,
              const IkTarget& target, double weight, Evaluation* out) {
  CalcRobotPoses(model, state, X_WPalm, &out->poses);
  const math::RigidTransform X_WTool =
      CalcChainEndPose(model, out->poses, target.chain) * target.X_EndTool;
  out->p_WTool = X_WTool.translation();
  internal::CalcPoseResidual(target.X_WTarget, X_WTool, weight, target.position_only,
                             &out->residual);
}

// The chain length scale: how far its joints reach, for weighing rotation against position.
double ChainLength(const ChainModel& chain) {
  double length = 0;
  for (const JointModel& joint : chain.joints)
    length += std::abs(joint.a) + (joint.type == JointType::kRevolute ? std::abs(joint.d) : 0);
  return std::max(length, 1e-3);
}

// The tool of one chain over the DOFs that move it.
class ChainIkProblem final : public internal::IkProblem {
 public:
  ChainIkProblem(const RobotModel& model, const RobotState& state,
                 const math::RigidTransform& X_WPalm, const IkTarget& target, double weight,
                 std::vector<int> active)
      : model_(model),
        state_(state),
        X_WPalm_(X_WPalm),
        target_(target),
        weight_(weight),
        active_(std::move(active)),
        end_{target.chain, static_cast<int>(model.chains[target.chain].links.size()) - 1} {}

  int variable_count() const override { return static_cast<int>(active_.size()); }
  double lower(int k) const override { return model_.dofs[active_[k]].min_value; }
  double upper(int k) const override { return model_.dofs[active_[k]].max_value; }

  void Evaluate(const std::vector<double>& x, internal::IkResidual* residual) override {
    EvaluateAt(x);
    *residual = evaluation_.residual;
  }

  void CalcJacobian(const std::vector<double>& x, Eigen::MatrixXd* J) override {
    // The descent asks right after evaluating the same point: its poses are still here.
    if (x != evaluated_x_) EvaluateAt(x);
    const Jacobian J6 =
        CalcDofJacobian(model_, state_, evaluation_.poses, end_, evaluation_.p_WTool);
    const int n = variable_count();
    J->resize(target_.position_only ? 3 : 6, n);
    for (int k = 0; k < n; ++k) {
      if (target_.position_only) {
        J->col(k) = J6.col(active_[k]).tail<3>();
      } else {
        J->col(k).head<3>() = weight_ * J6.col(active_[k]).head<3>();
        J->col(k).tail<3>() = J6.col(active_[k]).tail<3>();
      }
    }
  }

  /// Every DOF of the robot for the chain's DOFs at x.
  std::vector<double> DofValues(const std::vector<double>& x) {
    Configure(x);
    return state_.dof_values;
  }

 private:
  void EvaluateAt(const std::vector<double>& x) {
    Configure(x);
    multibody::Evaluate(model_, state_, X_WPalm_, target_, weight_, &evaluation_);
    evaluated_x_ = x;
  }

  void Configure(const std::vector<double>& x) {
    for (size_t k = 0; k < active_.size(); ++k) state_.dof_values[active_[k]] = x[k];
  }

  const RobotModel& model_;
  RobotState state_;
  math::RigidTransform X_WPalm_;
  const IkTarget& target_;
  double weight_;
  std::vector<int> active_;
  LinkRef end_;
  Evaluation evaluation_;
  std::vector<double> evaluated_x_;
};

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
  *position_error = eval.residual.position_error;
  *orientation_error = eval.residual.orientation_error;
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

  ChainIkProblem problem(model, state, X_WPalm, target, weight, active);
  std::vector<double> start(active.size());
  for (size_t k = 0; k < active.size(); ++k) start[k] = state.dof_values[active[k]];
  std::mt19937_64 random(options.seed);
  const internal::Descent best = internal::DescendWithRestarts(
      problem, start, options.restarts, &random,
      {options.position_tolerance, options.orientation_tolerance, options.max_iterations});

  IkResult result;
  result.converged = best.converged;
  result.dof_values = problem.DofValues(best.x);
  result.position_error = best.residual.position_error;
  result.orientation_error = best.residual.orientation_error;
  result.iterations = best.iterations;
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
