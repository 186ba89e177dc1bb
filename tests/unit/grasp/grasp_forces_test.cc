#include "graspsim/grasp/grasp_forces.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "graspsim/common/error.h"
#include "pinch_grasp.h"

namespace graspsim::grasp {
namespace {

constexpr double kMass = 0.4;  // kg
constexpr double kHalfWidth = 0.03;

// A load of magnitude W in the pinch's tangent plane (world y–z), at angle psi from −z towards
// +y. The contact frames of §5.3 on the faces x = ∓b have x axes ∓y and y axes −z, so the load
// sits at angle 90° ∓ psi in contact 0 / contact 1: on a pyramid edge when psi is a multiple of
// 2π/m (m divisible by 4), midway between two edges when psi = π/m.
ObjectWrench TangentLoad(double W, double psi) {
  ObjectWrench w = ObjectWrench::Zero();
  w(1) = W * std::sin(psi);
  w(2) = -W * std::cos(psi);
  return w;
}

// Each finger carries half the load tangentially (the torque about the centre of mass balances
// only then) and both squeeze equally, so N = W / (2 µ_eff), with µ_eff the extent of the
// pyramid's cross-section (a regular m-gon of circumradius µN) along the load: µ on an edge,
// µ cos(π/m) across the middle of a face.
TEST(GraspForces, PinchMatchesTheAnalyticNormalForce) {
  const double mu = 0.5;
  const double W = kMass * kStandardGravity;
  for (int m : {4, 8, 12}) {
    for (bool midway : {false, true}) {
      SCOPED_TRACE(::testing::Message() << m << " edges, midway " << midway);
      const auto pinch = testing::MakePinch(kHalfWidth, mu, /*coupled=*/false);
      GraspForceOptions options;
      options.cone_edges = m;
      const double psi = midway ? M_PI / m : 0;
      const ObjectWrench load = midway ? TangentLoad(W, psi) : WeightWrench(kMass);
      const auto out = OptimiseGraspForces(pinch.kinematics, load, {0, 0}, options);
      ASSERT_EQ(out.status, GraspForceStatus::kOptimal) << out.message;
      const double mu_eff = midway ? mu * std::cos(M_PI / m) : mu;
      const double N = W / (2 * mu_eff);
      EXPECT_NEAR(out.max_normal_force, N, 1e-9 * N);
      ASSERT_EQ(out.contact_forces.size(), 2u);
      for (const auto& f : out.contact_forces) {
        EXPECT_NEAR(f.z(), N, 1e-9 * N);
        EXPECT_NEAR(f.head<2>().norm(), W / 2, 1e-9 * W);
      }
      EXPECT_LT(out.residual, 1e-9);
      // Each finger's own DOF pushes with its normal force (J_h: unit speed along the normal).
      EXPECT_NEAR(out.dof_torques(0), N, 1e-9 * N);
      EXPECT_NEAR(out.dof_torques(1), N, 1e-9 * N);
    }
  }
}

TEST(GraspForces, FrictionlessPinchCannotHoldATangentialLoad) {
  const auto pinch = testing::MakePinch(kHalfWidth, 0.0, false);
  const auto out = OptimiseGraspForces(pinch.kinematics, WeightWrench(kMass), {0, 0});
  EXPECT_EQ(out.status, GraspForceStatus::kConesCannotBalance);
  EXPECT_NE(out.message.find("friction pyramids"), std::string::npos);
  EXPECT_TRUE(out.contact_forces.empty());
  // The same pinch holds a load along its axis, pushing into finger 1 (normal −x).
  ObjectWrench push = ObjectWrench::Zero();
  push(0) = 2.0;
  const auto held = OptimiseGraspForces(pinch.kinematics, push, {0, 0});
  ASSERT_EQ(held.status, GraspForceStatus::kOptimal) << held.message;
  EXPECT_NEAR(held.contact_forces[1].z(), 2.0, 1e-9);
  EXPECT_NEAR(held.contact_forces[0].z(), 0.0, 1e-9);
}

TEST(GraspForces, EffortLimitOfACoupledGripperBinds) {
  const double mu = 0.4;
  const double N = kMass * kStandardGravity / (2 * mu);  // weight along a pyramid edge
  // One DOF drives both fingers: τ = N0 + N1 = 2N.
  for (double factor : {1.01, 0.99}) {
    SCOPED_TRACE(factor);
    const auto pinch = testing::MakePinch(kHalfWidth, mu, true, factor * 2 * N);
    const auto out =
        OptimiseGraspForces(pinch.kinematics, WeightWrench(kMass), {pinch.hand.dofs[0].max_effort});
    if (factor > 1) {
      ASSERT_EQ(out.status, GraspForceStatus::kOptimal) << out.message;
      EXPECT_NEAR(out.dof_torques(0), 2 * N, 1e-8);
      EXPECT_LE(std::abs(out.dof_torques(0)), factor * 2 * N + 1e-9);
    } else {
      EXPECT_EQ(out.status, GraspForceStatus::kEffortLimits);
      EXPECT_NE(out.message.find("max effort"), std::string::npos);
    }
  }
  // Without effort limits the same problem is feasible; max effort 0 means unlimited.
  const auto pinch = testing::MakePinch(kHalfWidth, mu, true);
  GraspForceOptions off;
  off.effort_limits = false;
  EXPECT_EQ(OptimiseGraspForces(pinch.kinematics, WeightWrench(kMass), {1e-3}, off).status,
            GraspForceStatus::kOptimal);
  EXPECT_EQ(OptimiseGraspForces(pinch.kinematics, WeightWrench(kMass), {0}).status,
            GraspForceStatus::kOptimal);
}

// A slippery pinch (µ = 0.01) needs N = W / (2µ) ≈ 196 N per finger: beyond a 10 N gripper, so
// the effort limits are the reason; with µ = 0 no force at all would do, and the cones are.
TEST(GraspForces, TheReasonTellsSlipperyFromFrictionless) {
  const double W = kMass * kStandardGravity;
  const auto slippery = testing::MakePinch(kHalfWidth, 0.01, true, 10);
  const auto out = OptimiseGraspForces(slippery.kinematics, WeightWrench(kMass), {10});
  EXPECT_EQ(out.status, GraspForceStatus::kEffortLimits);
  GraspForceOptions unlimited;
  unlimited.effort_limits = false;
  const auto free = OptimiseGraspForces(slippery.kinematics, WeightWrench(kMass), {10}, unlimited);
  ASSERT_EQ(free.status, GraspForceStatus::kOptimal);
  EXPECT_NEAR(free.max_normal_force, W / (2 * 0.01), 1e-9 * W / 0.01);
  EXPECT_NEAR(free.dof_torques(0), W / 0.01, 1e-8 * W / 0.01);
  const auto frictionless = testing::MakePinch(kHalfWidth, 0.0, true, 10);
  EXPECT_EQ(OptimiseGraspForces(frictionless.kinematics, WeightWrench(kMass), {10}).status,
            GraspForceStatus::kConesCannotBalance);
}

TEST(GraspForces, NoContactsAndBadInput) {
  const auto pinch = testing::MakePinch(kHalfWidth, 0.5, false);
  GraspKinematics empty;
  empty.G = Eigen::MatrixXd::Zero(6, 0);
  empty.J_h = Eigen::MatrixXd::Zero(0, 2);
  EXPECT_EQ(OptimiseGraspForces(empty, WeightWrench(1), {0, 0}).status,
            GraspForceStatus::kNoContacts);
  EXPECT_THROW(OptimiseGraspForces(pinch.kinematics, WeightWrench(1), {0}), InputError);
  EXPECT_THROW(OptimiseGraspForces(pinch.kinematics, WeightWrench(1), {0, -1}), InputError);
  GraspForceOptions two;
  two.cone_edges = 2;
  EXPECT_THROW(OptimiseGraspForces(pinch.kinematics, WeightWrench(1), {0, 0}, two), InputError);
  ObjectWrench nan = WeightWrench(1);
  nan(3) = std::nan("");
  EXPECT_THROW(OptimiseGraspForces(pinch.kinematics, nan, {0, 0}), InputError);
}

// Random grasps of a sphere: 4–7 contacts with µ in [0.3, 1], random loads. Every optimal answer
// is inside the pyramids, in equilibrium to ~1e-9, has the largest normal force as its objective,
// and scales with the load (the LP is positively homogeneous).
TEST(GraspForces, RandomFeasibleGraspsAreInsideTheConesAndInEquilibrium) {
  std::mt19937 rng(42);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0, 1);
  const int m = 8;
  int optimal = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int k = 4 + trial % 4;
    std::vector<HandContact> contacts;
    for (int i = 0; i < k; ++i) {
      math::Vector3 dir(normal(rng), normal(rng), normal(rng));
      dir.normalize();
      collision::Contact c;
      c.p_W = 0.05 * dir;
      c.nhat_W = -dir;
      c.X_WC = collision::CalcContactFrame(c.p_W, c.nhat_W, math::RigidTransform::Identity());
      c.mu_static = 0.3 + 0.7 * uniform(rng);
      contacts.push_back({c, {-1, 0}});
    }
    multibody::RobotModel palm_only;
    const multibody::RobotState state;
    multibody::RobotPoses poses;
    const auto g = CalcGraspKinematics(contacts, palm_only, state, poses, math::Vector3::Zero());
    ObjectWrench w;
    for (int i = 0; i < 3; ++i) w(i) = 3 * normal(rng);
    for (int i = 3; i < 6; ++i) w(i) = 0.1 * normal(rng);
    const auto out = OptimiseGraspForces(g, w, {});
    if (out.status != GraspForceStatus::kOptimal) {
      EXPECT_EQ(out.status, GraspForceStatus::kConesCannotBalance);
      continue;
    }
    ++optimal;
    double largest = 0;
    for (int i = 0; i < k; ++i) {
      const math::Vector3& f = out.contact_forces[i];
      EXPECT_GE(f.z(), -1e-9);
      // Inside every face of the pyramid: the face between edges j and j+1 has outward normal
      // at angle (2j+1)π/m and lies at distance µ cos(π/m) f_z from the axis.
      for (int j = 0; j < m; ++j) {
        const double a = (2 * j + 1) * M_PI / m;
        EXPECT_LE(std::cos(a) * f.x() + std::sin(a) * f.y(),
                  g.mu[i] * std::cos(M_PI / m) * f.z() + 1e-9);
      }
      largest = std::max(largest, f.z());
    }
    EXPECT_LT(out.residual, 1e-9 * (1 + w.norm()));
    EXPECT_NEAR(out.max_normal_force, largest, 1e-9 * (1 + largest));
    const auto doubled = OptimiseGraspForces(g, 2 * w, {});
    ASSERT_EQ(doubled.status, GraspForceStatus::kOptimal);
    EXPECT_NEAR(doubled.max_normal_force, 2 * out.max_normal_force,
                1e-7 * (1 + out.max_normal_force));
  }
  EXPECT_GE(optimal, 30);
}

}  // namespace
}  // namespace graspsim::grasp
