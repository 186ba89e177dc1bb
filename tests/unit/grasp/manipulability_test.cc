#include "graspsim/grasp/manipulability.h"

#include <cmath>

#include <gtest/gtest.h>

#include "graspsim/common/error.h"
#include "graspsim/grasp/grasp_map.h"
#include "pinch_grasp.h"

namespace graspsim::grasp {
namespace {

// Three contacts at radius rho around the centre of mass in the x–y plane, 120° apart, normals
// towards the centre, each on a fingertip with three Cartesian DOFs (J_h = blockdiag(R_iᵀ), an
// orthogonal 9×9): fully actuated, so M = G (J_h J_hᵀ)⁻¹ Gᵀ = G Gᵀ. With Σ r_i = 0, G Gᵀ is
// block diagonal: 3·I for forces and Σ(|r|² I − r rᵀ) = diag(3ρ²/2, 3ρ²/2, 3ρ²) for torques, so
// det M = 27 · (27/4) ρ⁶ and the index 1/sqrt(det M) = 2 / (27 ρ³); the singular values are
// 1/sqrt(3) (three translations), sqrt(2/3)/ρ (two tilts) and 1/(sqrt(3) ρ) (spin about z).
struct Tripod {
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(6, 9);
  Eigen::MatrixXd J_h = Eigen::MatrixXd::Zero(9, 9);
};

Tripod MakeTripod(double rho) {
  Tripod t;
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * M_PI * i / 3;
    const math::Vector3 r(rho * std::cos(a), rho * std::sin(a), 0);
    const math::Matrix3 R =
        collision::CalcContactFrame(r, -r.normalized(), math::RigidTransform::Identity()).linear();
    math::Matrix3 S;
    S << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    t.G.block<3, 3>(0, 3 * i) = R;
    t.G.block<3, 3>(3, 3 * i) = S * R;
    t.J_h.block<3, 3>(3 * i, 3 * i) = R.transpose();
  }
  return t;
}

TEST(Manipulability, FullyActuatedTripodByHand) {
  const double rho = 0.04;
  const Tripod t = MakeTripod(rho);
  const auto out = CalcManipulability(t.G, t.J_h);
  EXPECT_EQ(out.grasp_map_rank, 6);
  EXPECT_TRUE(out.fully_actuated);
  EXPECT_EQ(out.compatible_dimension, 6);  // 9 DOFs, 3 of them would stretch the contacts
  EXPECT_EQ(out.controllable_directions, 6);
  EXPECT_NEAR(out.index, 2 / (27 * rho * rho * rho), 1e-9 * out.index);
  Eigen::VectorXd expected(6);
  expected << std::sqrt(2.0 / 3) / rho, std::sqrt(2.0 / 3) / rho, 1 / (std::sqrt(3.0) * rho),
      1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0);
  EXPECT_LT((out.singular_values - expected).norm(), 1e-9 * expected.norm());
  // Doubling every DOF's gearing doubles each object speed: index × 2⁶.
  EXPECT_NEAR(CalcManipulability(t.G, 2 * t.J_h).index, 64 * out.index, 1e-9 * 64 * out.index);
}

// The same tripod held by a real hand model: three fingers of three prismatic DH joints whose
// axes are z, −y and x (α = π/2 twists, θ = π/2 on the middle joint), one DOF per joint, the
// fingertips on the contacts. Orthonormal slide axes make J_h J_hᵀ = I again, so the index
// through CalcGraspKinematics must be the hand-calculated 2 / (27 ρ³).
TEST(Manipulability, TripodOfCartesianFingersThroughTheHandJacobian) {
  const double rho = 0.04;
  multibody::RobotModel hand;
  hand.name = "tripod";
  hand.class_name = "Hand";
  std::vector<HandContact> contacts;
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * M_PI * i / 3;
    const math::Vector3 r(rho * std::cos(a), rho * std::sin(a), 0);
    multibody::ChainModel chain;
    chain.X_PalmBase = math::MakeTranslation(r);
    for (int j = 0; j < 3; ++j) {
      multibody::JointModel joint;
      joint.type = multibody::JointType::kPrismatic;
      joint.alpha = j < 2 ? M_PI / 2 : 0;
      joint.theta = j == 1 ? M_PI / 2 : 0;
      joint.dof = 3 * i + j;
      joint.min_value = -0.01;
      joint.max_value = 0.01;
      chain.joints.push_back(joint);
      multibody::DofModel dof;
      dof.prismatic = true;
      dof.joints = {{i, j}};
      dof.static_ratios = {1};
      hand.dofs.push_back(dof);
    }
    chain.links.resize(1);
    chain.links[0].last_joint = 2;
    hand.chains.push_back(chain);
    collision::Contact c;
    c.p_W = r;
    c.nhat_W = -r.normalized();
    c.X_WC = collision::CalcContactFrame(c.p_W, c.nhat_W, math::RigidTransform::Identity());
    c.mu_static = 0.5;
    contacts.push_back({c, {i, 0}});
  }
  const auto state = multibody::MakeDefaultState(hand);
  multibody::RobotPoses poses;
  multibody::CalcRobotPoses(hand, state, math::RigidTransform::Identity(), &poses);
  const auto g = CalcGraspKinematics(contacts, hand, state, poses, math::Vector3::Zero());
  EXPECT_TRUE((g.J_h * g.J_h.transpose()).isIdentity(1e-12));
  const auto out = CalcManipulability(g.G, g.J_h);
  EXPECT_TRUE(out.fully_actuated);
  EXPECT_NEAR(out.index, 2 / (27 * rho * rho * rho), 1e-9 * out.index);
}

TEST(Manipulability, RedundantDofsLeaveTheEllipsoidAndUnderactuationZeroesIt) {
  const Tripod t = MakeTripod(0.05);
  // Three extra DOFs that move nothing (e.g. joints of an uninvolved finger): same ellipsoid.
  Eigen::MatrixXd J_extra = Eigen::MatrixXd::Zero(9, 12);
  J_extra.leftCols(9) = t.J_h;
  const auto redundant = CalcManipulability(t.G, J_extra);
  EXPECT_EQ(redundant.compatible_dimension, 9);
  EXPECT_NEAR(redundant.index, CalcManipulability(t.G, t.J_h).index, 1e-9 * redundant.index);
  // Only the first 5 DOFs: the hand cannot move the object in all six directions.
  const auto under = CalcManipulability(t.G, t.J_h.leftCols(5));
  EXPECT_FALSE(under.fully_actuated);
  EXPECT_LT(under.controllable_directions, 6);
  EXPECT_EQ(under.index, 0);
}

TEST(Manipulability, TwoPointContactsDoNotFixTheObject) {
  // The pinch leaves the spin about the x axis through both contacts free: rank G = 5.
  const auto pinch = testing::MakePinch(0.03, 0.5, false);
  const auto out = CalcManipulability(pinch.kinematics.G, pinch.kinematics.J_h);
  EXPECT_EQ(out.grasp_map_rank, 5);
  EXPECT_EQ(out.index, 0);
  // Two prismatic DOFs, 6 contact rows: not fully actuated; only squeezing motions that move
  // both fingers alike translate the box (along x), the rest would break a contact.
  EXPECT_FALSE(out.fully_actuated);
  EXPECT_EQ(out.controllable_directions, 1);
  EXPECT_THROW(CalcManipulability(pinch.kinematics.G, Eigen::MatrixXd::Zero(5, 2)), InputError);
}

}  // namespace
}  // namespace graspsim::grasp
