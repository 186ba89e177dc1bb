// Contact wrenches: the friction pyramid, the contact frame of §5.3 and the torque scaling.
#include "graspsim/grasp/contact_wrenches.h"

#include <cmath>

#include <gtest/gtest.h>

#include "graspsim/common/error.h"

namespace graspsim::grasp {
namespace {

using math::Vector3;

TEST(ContactAxes, FollowTheXAxisUnlessTheNormalIsAlongIt) {
  // n = −z: x = normalize(−z × X) = −y, y = n × x = −z × −y = −x.
  const math::Matrix3 R = CalcContactAxes(-Vector3::UnitZ());
  EXPECT_TRUE(R.col(0).isApprox(-Vector3::UnitY(), 1e-12));
  EXPECT_TRUE(R.col(1).isApprox(-Vector3::UnitX(), 1e-12));
  EXPECT_TRUE(R.col(2).isApprox(-Vector3::UnitZ(), 1e-12));
  // n = X: the Z axis is used instead, x = X × Z = −Y.
  const math::Matrix3 along = CalcContactAxes(Vector3::UnitX());
  EXPECT_TRUE(along.col(0).isApprox(-Vector3::UnitY(), 1e-12));
  EXPECT_NEAR(along.determinant(), 1, 1e-12);
  EXPECT_TRUE((along.transpose() * along).isIdentity(1e-12));
}

TEST(ContactWrenches, EdgesAreNormalPlusMuTimesTheTangentCircle) {
  GraspContact contact;
  contact.p_F = Vector3(0, 0, 0.1);
  contact.nhat_F = -Vector3::UnitZ();
  contact.mu = 0.5;
  const double radius = 0.2;
  const auto wrenches = CalcContactWrenches(contact, Vector3::Zero(), radius, 4);
  ASSERT_EQ(wrenches.size(), 4u);
  // Axes as in the test above: x = −Y, y = −X; θ = 0, 90°, 180°, 270°.
  const Vector3 expected_forces[4] = {Vector3(0, -0.5, -1), Vector3(-0.5, 0, -1),
                                      Vector3(0, 0.5, -1), Vector3(0.5, 0, -1)};
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(wrenches[k].head<3>().isApprox(expected_forces[k], 1e-12)) << k;
    const Vector3 torque = contact.p_F.cross(expected_forces[k]) / radius;
    EXPECT_TRUE(wrenches[k].tail<3>().isApprox(torque, 1e-12)) << k;
  }
  // The torque of edge 0: (0, 0, 0.1) × (0, −0.5, −1) = (0.05, 0, 0), over 0.2.
  EXPECT_NEAR(wrenches[0][3], 0.25, 1e-12);
}

TEST(ContactWrenches, AGivenFrameIsUsedAndTorquesAreAboutTheOrigin) {
  GraspContact contact;
  contact.p_F = Vector3(1, 2, 3);
  contact.nhat_F = Vector3::UnitY();
  contact.mu = 1;
  math::Matrix3 R;
  R << Vector3::UnitZ(), Vector3::UnitX(), Vector3::UnitY();
  contact.R_FC = R;
  const Vector3 origin(1, 1, 1);
  const auto wrenches = CalcContactWrenches(contact, origin, 2, 8);
  ASSERT_EQ(wrenches.size(), 8u);
  const Vector3 force0 = Vector3::UnitY() + Vector3::UnitZ();  // θ = 0 → the frame's x
  EXPECT_TRUE(wrenches[0].head<3>().isApprox(force0, 1e-12));
  EXPECT_TRUE(wrenches[0].tail<3>().isApprox(Vector3(0, 1, 2).cross(force0) / 2, 1e-12));
}

TEST(ContactWrenches, AFrictionlessContactHasOnlyItsNormalWrench) {
  GraspContact contact;
  contact.p_F = Vector3(0.1, 0, 0);
  contact.nhat_F = -Vector3::UnitX();
  const auto wrenches = CalcContactWrenches(contact, Vector3(0, 0.1, 0), 0.1, 8);
  ASSERT_EQ(wrenches.size(), 1u);
  Wrench expected;
  // Lever (0.1, −0.1, 0) × (−1, 0, 0) = (0, 0, −0.1), over the radius 0.1.
  expected << -1, 0, 0, 0, 0, -1;
  EXPECT_TRUE(wrenches[0].isApprox(expected, 1e-12));
}

TEST(GraspWrenches, BadInputIsRefused) {
  GraspContacts grasp;
  grasp.contacts.resize(1);
  EXPECT_NO_THROW(CalcGraspWrenches(grasp, 8));
  EXPECT_THROW(CalcGraspWrenches(grasp, 0), InputError);
  grasp.max_radius = 0;
  EXPECT_THROW(CalcGraspWrenches(grasp, 8), InputError);
  grasp.max_radius = 1;
  grasp.contacts[0].nhat_F = Vector3(0, 0, 2);
  EXPECT_THROW(CalcGraspWrenches(grasp, 8), InputError);
  grasp.contacts[0].nhat_F = Vector3::UnitZ();
  grasp.contacts[0].mu = -0.1;
  EXPECT_THROW(CalcGraspWrenches(grasp, 8), InputError);
}

}  // namespace
}  // namespace graspsim::grasp
