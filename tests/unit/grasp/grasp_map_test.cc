#include "graspsim/grasp/grasp_map.h"

#include <random>

#include <gtest/gtest.h>

#include "graspsim/common/error.h"
#include "pinch_grasp.h"

namespace graspsim::grasp {
namespace {

TEST(GraspMap, PinchByHand) {
  const double b = 0.03;
  const auto pinch = testing::MakePinch(b, 0.5, /*coupled=*/true);
  const auto& g = pinch.kinematics;
  ASSERT_EQ(g.G.rows(), 6);
  ASSERT_EQ(g.G.cols(), 6);
  ASSERT_EQ(g.J_h.rows(), 6);
  ASSERT_EQ(g.J_h.cols(), 1);
  // Contact 0 at (−b, 0, 0), normal +x: a unit normal force pushes the box along +x with no
  // torque; a unit force along its frame's x axis (world −y, §5.3) gives torque r × (−y) = b z.
  Eigen::Matrix<double, 6, 1> normal0, tangent0;
  normal0 << 1, 0, 0, 0, 0, 0;
  tangent0 << 0, -1, 0, 0, 0, b;
  EXPECT_TRUE(g.G.col(2).isApprox(normal0, 1e-12));
  EXPECT_TRUE(g.G.col(0).isApprox(tangent0, 1e-12));
  // Closing the gripper moves both fingertips along their contact normals at unit speed.
  Eigen::Matrix<double, 6, 1> closing;
  closing << 0, 0, 1, 0, 0, 1;
  EXPECT_LT((g.J_h.col(0) - closing).norm(), 1e-12);
  EXPECT_EQ(g.mu, std::vector<double>({0.5, 0.5}));
}

TEST(GraspMap, TransposeGivesContactVelocitiesOfAnObjectTwist) {
  const auto pinch = testing::MakePinch(0.04, 0.5, false);
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, 6, 1> twist;
  for (int i = 0; i < 6; ++i) twist(i) = normal(rng);
  const Eigen::VectorXd u = pinch.kinematics.G.transpose() * twist;
  for (int i = 0; i < 2; ++i) {
    const math::Vector3 r = pinch.kinematics.p_W[i] - pinch.kinematics.p_WCom;
    const math::Vector3 v = twist.head<3>() + twist.tail<3>().cross(r);
    EXPECT_LT((pinch.kinematics.R_WC[i].transpose() * v - u.segment<3>(3 * i)).norm(), 1e-12);
  }
}

TEST(GraspMap, PalmContactHasNoJacobianAndBadNormalThrows) {
  auto pinch = testing::MakePinch(0.03, 0.5, true);
  pinch.contacts[0].link = {-1, 0};
  const auto g = CalcGraspKinematics(pinch.contacts, pinch.hand, pinch.state, pinch.poses,
                                     math::Vector3::Zero());
  EXPECT_TRUE(g.J_h.topRows<3>().isZero());
  EXPECT_FALSE(g.J_h.bottomRows<3>().isZero());
  pinch.contacts[1].contact.nhat_W *= 2;
  EXPECT_THROW(CalcGraspKinematics(pinch.contacts, pinch.hand, pinch.state, pinch.poses,
                                   math::Vector3::Zero()),
               InputError);
  pinch.contacts[1].contact.nhat_W = math::Vector3::UnitX();
  pinch.contacts[1].link = {5, 0};
  EXPECT_THROW(CalcGraspKinematics(pinch.contacts, pinch.hand, pinch.state, pinch.poses,
                                   math::Vector3::Zero()),
               InputError);
}

}  // namespace
}  // namespace graspsim::grasp
