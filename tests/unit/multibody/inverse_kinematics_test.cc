#include "graspsim/multibody/inverse_kinematics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "graspsim/common/error.h"
#include "graspsim/multibody/ik_solver_registry.h"
#include "graspsim/multibody/puma560_ik.h"

namespace graspsim::multibody {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A planar two-link arm in the palm's x–y plane, links 0.3 m and 0.2 m, one DOF per joint;
// joint 1 may bend only to [−90°, 90°].
RobotModel MakePlanarArm() {
  RobotModel robot;
  robot.name = "planar";
  robot.class_name = "Robot";
  ChainModel chain;
  for (int j = 0; j < 2; ++j) {
    JointModel joint;
    joint.a = j == 0 ? 0.3 : 0.2;
    joint.dof = j;
    joint.min_value = j == 0 ? -kPi : -kPi / 2;
    joint.max_value = j == 0 ? kPi : kPi / 2;
    chain.joints.push_back(joint);
    LinkModel link;
    link.last_joint = j;
    chain.links.push_back(link);
    DofModel dof;
    dof.joints = {{0, j}};
    dof.static_ratios = {1.0};
    dof.min_value = joint.min_value;
    dof.max_value = joint.max_value;
    robot.dofs.push_back(dof);
  }
  robot.chains = {chain};
  return robot;
}

IkTarget PositionTarget(double x, double y) {
  IkTarget target;
  target.position_only = true;
  target.X_WTarget = math::MakeTranslation(math::Vector3(x, y, 0));
  return target;
}

TEST(DampedLeastSquares, ReachesAPlanarTargetWithinTheLimits) {
  const RobotModel arm = MakePlanarArm();
  const IkResult result = SolveIkByDampedLeastSquares(
      arm, MakeDefaultState(arm), math::RigidTransform::Identity(), PositionTarget(0.1, 0.35));
  ASSERT_TRUE(result.converged) << result.reason;
  EXPECT_TRUE(result.reason.empty());
  EXPECT_LT(result.position_error, 1e-9);
  EXPECT_LE(std::abs(result.dof_values[1]), kPi / 2);
  const double x = 0.3 * std::cos(result.dof_values[0]) +
                   0.2 * std::cos(result.dof_values[0] + result.dof_values[1]);
  const double y = 0.3 * std::sin(result.dof_values[0]) +
                   0.2 * std::sin(result.dof_values[0] + result.dof_values[1]);
  EXPECT_NEAR(x, 0.1, 1e-9);
  EXPECT_NEAR(y, 0.35, 1e-9);
}

TEST(DampedLeastSquares, ATargetInsideTheElbowLimitFailsAtTheLimit) {
  // 0.15 m from the shoulder needs the elbow bent by 151°, past its 90° limit: the closest
  // configuration holds the elbow at the limit, √(0.3² + 0.2²) = 0.36 m out, 0.21 m too far.
  const RobotModel arm = MakePlanarArm();
  const IkResult result = SolveIkByDampedLeastSquares(
      arm, MakeDefaultState(arm), math::RigidTransform::Identity(), PositionTarget(0.15, 0));
  EXPECT_FALSE(result.converged);
  EXPECT_FALSE(result.reason.empty());
  EXPECT_NEAR(std::abs(result.dof_values[1]), kPi / 2, 1e-9);
  EXPECT_NEAR(result.position_error, std::hypot(0.3, 0.2) - 0.15, 1e-6);
}

TEST(DampedLeastSquares, BeyondTheReachTheArmStretchesTowardsTheTarget) {
  const RobotModel arm = MakePlanarArm();
  const IkResult result = SolveIkByDampedLeastSquares(
      arm, MakeDefaultState(arm), math::RigidTransform::Identity(), PositionTarget(0, 2));
  EXPECT_FALSE(result.converged);
  EXPECT_NEAR(result.position_error, 1.5, 1e-6);
  EXPECT_NEAR(result.dof_values[0], kPi / 2, 1e-3);
  EXPECT_NEAR(result.dof_values[1], 0, 1e-3);
}

TEST(DampedLeastSquares, BadChainOrStateIsAnInputError) {
  const RobotModel arm = MakePlanarArm();
  IkTarget target = PositionTarget(0.1, 0.1);
  target.chain = 1;
  EXPECT_THROW(SolveIk(arm, MakeDefaultState(arm), math::RigidTransform::Identity(), target),
               InputError);
  RobotState short_state = MakeDefaultState(arm);
  short_state.dof_values.pop_back();
  EXPECT_THROW(
      SolveIk(arm, short_state, math::RigidTransform::Identity(), PositionTarget(0.1, 0.1)),
      InputError);
}

TEST(IkSolverRegistry, ARegisteredSolverIsUsedAndMayDecline) {
  const RobotModel arm = MakePlanarArm();
  IkSolverRegistry registry;
  int calls = 0;
  registry.Register("Robot",
                    [&](const RobotModel&, const RobotState& state, const math::RigidTransform&,
                        const IkTarget& target, const IkOptions&) -> std::optional<IkResult> {
                      ++calls;
                      if (target.X_WTarget.translation().x() < 0) return std::nullopt;  // declines
                      IkResult result;
                      result.converged = true;
                      result.dof_values = state.dof_values;
                      result.solver = "test";
                      return result;
                    });
  const RobotState state = MakeDefaultState(arm);
  EXPECT_EQ(
      SolveIk(arm, state, math::RigidTransform::Identity(), PositionTarget(0.1, 0.3), {}, registry)
          .solver,
      "test");
  EXPECT_EQ(
      SolveIk(arm, state, math::RigidTransform::Identity(), PositionTarget(-0.1, 0.3), {}, registry)
          .solver,
      "damped least squares");
  EXPECT_EQ(calls, 2);
  registry.Unregister("Robot");
  EXPECT_FALSE(registry.Find("Robot"));
  EXPECT_THROW(registry.Register("", AnalyticIkSolver()), InputError);
  EXPECT_TRUE(IkSolverRegistry::Global().Find("Puma560"));
}

TEST(IkSolverRegistry, APuma560TypeWithoutThePumaStructureFallsBack) {
  RobotModel arm = MakePlanarArm();
  arm.class_name = "Puma560";
  EXPECT_NE(CheckPuma560Structure(arm), "");
  EXPECT_THROW(CalcPuma560Solutions(arm, math::RigidTransform::Identity(), {}), InputError);
  const IkResult result = SolveIk(arm, MakeDefaultState(arm), math::RigidTransform::Identity(),
                                  PositionTarget(0.1, 0.35));
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.solver, "damped least squares");
}

}  // namespace
}  // namespace graspsim::multibody
