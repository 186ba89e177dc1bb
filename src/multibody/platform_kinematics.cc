#include "graspsim/multibody/platform_kinematics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "graspsim/common/error.h"
#include "graspsim/multibody/ik_solver_registry.h"
#include "graspsim/multibody/jacobian.h"
#include "multibody/internal_damped_least_squares.h"

namespace graspsim::multibody {
namespace {

void CheckRobot(const WorldModel& model, int robot) {
  if (robot < 0 || robot >= static_cast<int>(model.robots.size()))
    throw InputError("no robot " + std::to_string(robot) + " (world has " +
                     std::to_string(model.robots.size()) + " robots)");
}

// The DOFs of a robot that move some joint of `chain`.
std::vector<int> DofsMovingChain(const RobotModel& model, const RobotState& state, int chain) {
  const Eigen::MatrixXd C = CalcCouplingMatrix(model, state);
  int first = 0;
  for (int c = 0; c < chain; ++c) first += static_cast<int>(model.chains[c].joints.size());
  const int joints = static_cast<int>(model.chains[chain].joints.size());
  std::vector<int> dofs;
  for (int d = 0; d < static_cast<int>(model.dofs.size()); ++d)
    if (joints > 0 && C.block(first, d, joints, 1).cwiseAbs().maxCoeff() > 0) dofs.push_back(d);
  return dofs;
}

// The base pose of the robot below a stack of carriers, over the DOFs of every carrier that
// moves: the top carrier's palm stays where it is, each carrier's chain end carries the next.
class PlatformIkProblem final : public internal::IkProblem {
 public:
  struct Level {
    const RobotModel* model = nullptr;
    RobotState state;
    int chain = 0;
    math::RigidTransform X_EndChild;
    std::vector<int> dofs;
    int first = 0;     // index of its first DOF in x
    double reach = 0;  // CalcCarrierReach
    RobotPoses poses;
  };

  PlatformIkProblem(std::vector<Level> levels, const math::RigidTransform& X_WTop,
                    const math::RigidTransform& X_WTarget, bool position_only)
      : levels_(std::move(levels)),
        X_WTop_(X_WTop),
        X_WTarget_(X_WTarget),
        position_only_(position_only) {
    double reach = 0;
    for (Level& level : levels_) {
      level.first = static_cast<int>(bounds_.size());
      for (int d : level.dofs)
        bounds_.emplace_back(level.model->dofs[d].min_value, level.model->dofs[d].max_value);
      reach += level.reach;
    }
    weight_ = std::max(reach, 1e-3);
  }

  int variable_count() const override { return static_cast<int>(bounds_.size()); }
  double lower(int k) const override { return bounds_[k].first; }
  double upper(int k) const override { return bounds_[k].second; }

  void Evaluate(const std::vector<double>& x, internal::IkResidual* residual) override {
    internal::CalcPoseResidual(X_WTarget_, Place(x), weight_, position_only_, residual);
  }

  void CalcJacobian(const std::vector<double>& x, Eigen::MatrixXd* J) override {
    // The descent asks right after evaluating the same point: the levels' poses are still set.
    if (x != placed_x_) Place(x);
    const math::Vector3 p_W = X_WPlaced_.translation();
    J->resize(position_only_ ? 3 : 6, variable_count());
    for (const Level& level : levels_) {
      const LinkRef end{level.chain,
                        static_cast<int>(level.model->chains[level.chain].links.size()) - 1};
      const Jacobian J6 = CalcDofJacobian(*level.model, level.state, level.poses, end, p_W);
      for (size_t k = 0; k < level.dofs.size(); ++k) {
        if (position_only_) {
          J->col(level.first + k) = J6.col(level.dofs[k]).tail<3>();
        } else {
          J->col(level.first + k).head<3>() = weight_ * J6.col(level.dofs[k]).head<3>();
          J->col(level.first + k).tail<3>() = J6.col(level.dofs[k]).tail<3>();
        }
      }
    }
  }

  const std::vector<Level>& levels() const { return levels_; }

  // Sets the levels' DOF values to x and returns where the base below them is.
  math::RigidTransform Place(const std::vector<double>& x) {
    math::RigidTransform X = X_WTop_;
    for (Level& level : levels_) {
      for (size_t k = 0; k < level.dofs.size(); ++k)
        level.state.dof_values[level.dofs[k]] = x[level.first + k];
      CalcRobotPoses(*level.model, level.state, X, &level.poses);
      X = CalcChainEndPose(*level.model, level.poses, level.chain) * level.X_EndChild;
    }
    placed_x_ = x;
    X_WPlaced_ = X;
    return X;
  }

 private:
  std::vector<Level> levels_;  // top carrier first
  math::RigidTransform X_WTop_;
  math::RigidTransform X_WTarget_;
  bool position_only_ = false;
  std::vector<std::pair<double, double>> bounds_;
  double weight_ = 1;
  std::vector<double> placed_x_;
  math::RigidTransform X_WPlaced_ = math::RigidTransform::Identity();
};

std::string Number(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// The carriers [0, levels) solved together by damped least squares, from the state.
PlatformIkResult SolveTogether(const WorldModel& model, const WorldState& state,
                               const WorldPoses& poses, const std::vector<Carrier>& carriers,
                               int levels, const math::RigidTransform& X_WBase,
                               const PlatformIkOptions& options) {
  std::vector<PlatformIkProblem::Level> stack;
  std::vector<double> start;
  for (int i = levels - 1; i >= 0; --i) {
    const Carrier& carrier = carriers[i];
    PlatformIkProblem::Level level;
    level.model = model.robots[carrier.robot].model.get();
    level.state = state.robots[carrier.robot];
    level.chain = carrier.chain;
    level.X_EndChild = carrier.X_EndChild;
    level.dofs = DofsMovingChain(*level.model, level.state, carrier.chain);
    level.reach = CalcCarrierReach(model, carrier);
    for (int d : level.dofs) start.push_back(level.state.dof_values[d]);
    stack.push_back(std::move(level));
  }
  const int top = carriers[levels - 1].robot;
  PlatformIkProblem problem(std::move(stack), poses.robots[top].X_WPalm, X_WBase,
                            options.position_only);
  std::mt19937_64 random(options.ik.seed);
  const internal::Descent best = internal::DescendWithRestarts(
      problem, start, options.ik.restarts, &random,
      {options.ik.position_tolerance, options.ik.orientation_tolerance, options.ik.max_iterations});
  problem.Place(best.x);

  PlatformIkResult result;
  result.converged = best.converged;
  result.levels_used = levels;
  result.position_error = best.residual.position_error;
  result.orientation_error = best.residual.orientation_error;
  result.iterations = best.iterations;
  result.solver = "damped least squares over " + std::to_string(levels) + " robots";
  // Parent first, as the result promises.
  for (int i = 0; i < levels; ++i)
    result.carriers.push_back(
        {carriers[i].robot, problem.levels()[levels - 1 - i].state.dof_values});
  std::string names;
  for (int i = 0; i < levels; ++i)
    names += (i == 0            ? ""
              : i + 1 == levels ? " and "
                                : ", ") +
             model.robots[carriers[i].robot].model->name;
  if (!result.converged)
    result.reason = "out of reach of " + names +
                    " together within their DOF limits: the closest configuration found is " +
                    Number(result.position_error) + " m and " + Number(result.orientation_error) +
                    " rad away (" + std::to_string(std::max(options.ik.restarts, 0) + 1) +
                    " starts)";
  return result;
}

}  // namespace

double CalcCarrierReach(const WorldModel& model, const Carrier& carrier) {
  double reach = carrier.X_EndChild.translation().norm();
  for (const JointModel& joint :
       model.robots.at(carrier.robot).model->chains.at(carrier.chain).joints)
    reach += std::abs(joint.a) + std::abs(joint.d);
  return reach;
}

std::vector<Carrier> CalcCarriers(const WorldModel& model, int robot) {
  CheckRobot(model, robot);
  std::vector<Carrier> carriers;
  for (const RobotConnection* connection = model.FindParentConnection(robot); connection;
       connection = model.FindParentConnection(connection->parent_robot)) {
    if (carriers.size() >= model.robots.size())
      throw InputError("robot connections form a cycle through robot " + std::to_string(robot));
    carriers.push_back(
        {connection->parent_robot, connection->parent_chain, connection->X_EndChild});
  }
  return carriers;
}

PlatformIkResult SolvePlatformIk(const WorldModel& model, const WorldState& state, int robot,
                                 const math::RigidTransform& X_WBase,
                                 const PlatformIkOptions& options) {
  CheckRobot(model, robot);
  if (!X_WBase.matrix().allFinite()) throw InputError("base pose target is not finite");
  const WorldPoses poses = CalcWorldPoses(model, state);  // validates the world and the state
  const std::vector<Carrier> carriers = CalcCarriers(model, robot);
  PlatformIkResult result;
  if (carriers.empty()) {
    result.converged = true;
    result.solver = "none (a root robot is placed directly)";
    return result;
  }
  // The parent alone first: an analytic solver applies there, and moving one robot disturbs
  // the platform least.
  const Carrier& parent = carriers.front();
  const RobotModel& parent_model = *model.robots[parent.robot].model;
  IkTarget target;
  target.chain = parent.chain;
  target.X_WTarget = X_WBase;
  target.X_EndTool = parent.X_EndChild;
  target.position_only = options.position_only;
  const int levels = std::min<int>(std::max(options.levels, 1), carriers.size());
  // When the carriers above may help, a failed try of the parent alone needs no search for its
  // closest configuration (an analytic solver's fallback): the joint solve reports instead.
  IkOptions alone_options = options.ik;
  if (levels > 1) alone_options.restarts = 0;
  const IkResult alone = SolveIk(parent_model, state.robots[parent.robot],
                                 poses.robots[parent.robot].X_WPalm, target, alone_options);
  result.converged = alone.converged;
  result.carriers = {{parent.robot, alone.dof_values}};
  result.levels_used = 1;
  result.position_error = alone.position_error;
  result.orientation_error = alone.orientation_error;
  result.iterations = alone.iterations;
  result.solver = alone.solver;
  result.reason = alone.converged ? "" : "robot " + parent_model.name + ": " + alone.reason;
  if (alone.converged || levels < 2) return result;

  PlatformIkResult together =
      SolveTogether(model, state, poses, carriers, levels, X_WBase, options);
  together.iterations += result.iterations;
  return together;
}

BaseMoveResult SetRobotBasePose(const WorldModel& model, WorldState* state, int robot,
                                const math::RigidTransform& X_WBase,
                                const PlatformIkOptions& options) {
  BaseMoveResult result;
  result.ik = SolvePlatformIk(model, *state, robot, X_WBase, options);
  if (!result.ik.converged) {
    result.reason = "the base of robot " + model.robots[robot].model->name +
                    " cannot be placed there: " + result.ik.reason;
    return result;
  }
  WorldState moved = *state;
  if (result.ik.carriers.empty()) {
    moved.X_WRobot[robot] = X_WBase;
  } else {
    for (const CarrierDofs& carrier : result.ik.carriers)
      moved.robots[carrier.robot].dof_values = carrier.dof_values;
  }
  // Every mounted robot's palm pose is derived; the state keeps them in step.
  const WorldPoses poses = CalcWorldPoses(model, moved);
  StorePalmPoses(poses, &moved);
  const math::RigidTransform& X_WReached = poses.robots[robot].X_WPalm;
  result.attachment_error = (X_WReached.translation() - X_WBase.translation()).norm();
  result.attachment_orientation_error =
      Eigen::AngleAxisd(X_WBase.linear() * X_WReached.linear().transpose()).angle();
  *state = std::move(moved);
  result.moved = true;
  return result;
}

}  // namespace graspsim::multibody
