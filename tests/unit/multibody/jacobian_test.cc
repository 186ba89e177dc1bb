#include "graspsim/multibody/jacobian.h"

#include <gtest/gtest.h>

#include "graspsim/common/error.h"

namespace graspsim::multibody {
namespace {

// A planar finger in the palm's x–y plane: revolute joint 0 (a = 0.1) then prismatic joint 1
// sliding along the z axis of its proximal frame after a 90° twist; DOF 0 drives joint 0 and, at
// ratio 0.5, a second revolute joint of chain 1.
RobotModel MakeRobot() {
  RobotModel robot;
  robot.name = "jac";
  robot.class_name = "Hand";
  ChainModel chain0;
  JointModel j0;
  j0.a = 0.1;
  j0.dof = 0;
  j0.min_value = -1;
  j0.max_value = 1;
  JointModel j1;
  j1.type = JointType::kPrismatic;
  j1.alpha = 0;
  j1.dof = 1;
  j1.max_value = 0.05;
  chain0.joints = {j0, j1};
  chain0.links.resize(2);
  chain0.links[0].last_joint = 0;
  chain0.links[1].last_joint = 1;
  ChainModel chain1;
  JointModel k0;
  k0.a = 0.2;
  k0.dof = 0;
  k0.ratio = 0.5;
  chain1.joints = {k0};
  chain1.links.resize(1);
  robot.chains = {chain0, chain1};
  DofModel d0;
  d0.type = DofType::kBreakaway;
  d0.joints = {{0, 0}, {1, 0}};
  d0.static_ratios = {1.0, 0.5};
  d0.min_value = -1;
  d0.max_value = 1;
  DofModel d1;
  d1.prismatic = true;
  d1.joints = {{0, 1}};
  d1.static_ratios = {1.0};
  d1.max_value = 0.05;
  robot.dofs = {d0, d1};
  return robot;
}

TEST(Jacobian, PlanarRevoluteAndPrismaticByHand) {
  const RobotModel robot = MakeRobot();
  RobotState state = MakeDefaultState(robot);
  state.dof_values = {0.0, 0.02};
  RobotPoses poses;
  CalcRobotPoses(robot, state, math::RigidTransform::Identity(), &poses);
  // Tip of link 1 of chain 0: at (0.1, 0, 0.02). Joint 0 turns about world z at the origin:
  // v = z × p = (0, 0.1, 0); joint 1 slides along z (its proximal frame is link 0's frame).
  const math::Vector3 p(0.1, 0, 0.02);
  const Jacobian J = CalcChainJacobian(robot, state, poses, {0, 1}, p);
  ASSERT_EQ(J.cols(), 2);
  EXPECT_TRUE(J.col(0).isApprox((Eigen::Matrix<double, 6, 1>() << 0, 0, 1, 0, 0.1, 0).finished()));
  EXPECT_TRUE(J.col(1).isApprox((Eigen::Matrix<double, 6, 1>() << 0, 0, 0, 0, 0, 1).finished()));
  // Link 0 is not moved by joint 1.
  EXPECT_TRUE(CalcChainJacobian(robot, state, poses, {0, 0}, p).col(1).isZero());
  // Chain 1 in DOF space: only DOF 0, at ratio 0.5; the tip (0.2, 0, 0) moves at 0.5·(0, 0.2, 0).
  const Jacobian Jd = CalcDofJacobian(robot, state, poses, {1, 0}, math::Vector3(0.2, 0, 0));
  ASSERT_EQ(Jd.cols(), 2);
  EXPECT_TRUE(
      Jd.col(0).isApprox((Eigen::Matrix<double, 6, 1>() << 0, 0, 0.5, 0, 0.1, 0).finished()));
  EXPECT_TRUE(Jd.col(1).isZero());
  // The palm moves with no DOF.
  EXPECT_TRUE(CalcDofJacobian(robot, state, poses, {-1, 0}, p).isZero());
}

TEST(Jacobian, BrokenAwayJointContributesNothing) {
  const RobotModel robot = MakeRobot();
  RobotState state = MakeDefaultState(robot);
  state.breakaway[0][1] = 0.3;  // chain 1's joint has slipped its clutch
  RobotPoses poses;
  CalcRobotPoses(robot, state, math::RigidTransform::Identity(), &poses);
  EXPECT_TRUE(CalcDofJacobian(robot, state, poses, {1, 0}, math::Vector3(0.2, 0, 0)).isZero());
  EXPECT_FALSE(CalcDofJacobian(robot, state, poses, {0, 0}, math::Vector3(0.1, 0, 0)).isZero());
  const Eigen::MatrixXd C = CalcCouplingMatrix(robot, state);
  ASSERT_EQ(C.rows(), 3);
  EXPECT_EQ(C(0, 0), 1);
  EXPECT_EQ(C(1, 1), 1);
  EXPECT_EQ(C(2, 0), 0);
}

TEST(Jacobian, UnknownLinkIsAnInputError) {
  const RobotModel robot = MakeRobot();
  const RobotState state = MakeDefaultState(robot);
  RobotPoses poses;
  CalcRobotPoses(robot, state, math::RigidTransform::Identity(), &poses);
  EXPECT_THROW(CalcDofJacobian(robot, state, poses, {2, 0}, math::Vector3::Zero()), InputError);
  EXPECT_THROW(CalcDofJacobian(robot, state, poses, {0, 2}, math::Vector3::Zero()), InputError);
}

}  // namespace
}  // namespace graspsim::multibody
