// CalcAdvanceBound certifies a step along a motion: sampled densely, no point of the step may
// bring the meshes within the floor. Random rigid motions (translation + rotation about a fixed
// axis) of a box near a bar and a sphere.
#include <gtest/gtest.h>

#include <random>

#include "graspsim/collision/collision_model.h"
#include "graspsim/geometry/primitive_meshes.h"
#include "random_poses.h"
#include "test_worlds.h"

namespace graspsim::collision {
namespace {

multibody::WorldModel TwoBodies(geometry::TriangleMesh a, geometry::TriangleMesh b) {
  multibody::WorldModel world;
  world.bodies.push_back(testing::MakeBody("a", std::move(a), multibody::BodyRole::kGraspable));
  world.bodies.push_back(testing::MakeBody("b", std::move(b), multibody::BodyRole::kGraspable));
  return world;
}

using graspsim::testing::RandomPose;

// A rigid motion per unit s: velocity v of the body's origin and angular velocity w about it
// (world frame), with the bound a caller would give for it.
struct RigidMotion {
  math::Vector3 v = math::Vector3::Zero(), w = math::Vector3::Zero();

  static RigidMotion Random(std::mt19937_64& random) {
    std::normal_distribution<double> gauss;
    return {0.1 * math::Vector3(gauss(random), gauss(random), gauss(random)),
            3 * math::Vector3(gauss(random), gauss(random), gauss(random))};
  }
  math::RigidTransform At(const math::RigidTransform& X_start, double s) const {
    math::RigidTransform X = X_start;
    if (w.norm() > 0)
      X.linear() =
          Eigen::AngleAxisd(s * w.norm(), w.normalized()).toRotationMatrix() * X_start.linear();
    X.translation() = X_start.translation() + s * v;
    return X;
  }
  // Set at X_WBody and queried later, at a turned pose (the axis stays fixed in the body).
  PointSpeedBound Bound(const math::RigidTransform& X_WBody, bool use_direction) const {
    PointSpeedBound speed;
    speed.linear = v.norm();
    if (use_direction && v.norm() > 0) speed.linear_direction = v.normalized();
    speed.linear_fixed_in_world = true;
    speed.angular_speed = w.norm();
    if (w.norm() > 0) {
      PointSpeedBound::Rotation rotation;
      rotation.rate = w.norm();
      rotation.axis_B = X_WBody.linear().transpose() * w.normalized();
      speed.rotations.push_back(rotation);
    }
    return speed;
  }
};

// Certified steps sampled densely: no point of a step may bring the meshes within the floor.
// With `both_move` the second mesh turns and slides too, so the two bodies share the gap.
void CheckCertificates(const geometry::TriangleMesh& moving, const geometry::TriangleMesh& other,
                       bool use_direction, uint64_t seed, int trials = 400,
                       bool both_move = false) {
  const CollisionModel model(TwoBodies(moving, other));
  std::mt19937_64 random(seed);
  std::normal_distribution<double> gauss;
  const double floor = 2.5e-5;
  int tested = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const math::RigidTransform X_WA = RandomPose(random, 0.04);
    const math::RigidTransform X_WB = math::RigidTransform::Identity();
    if (CalcCollision(model.geometry(0), X_WA, model.geometry(1), X_WB)) continue;
    const RigidMotion motion_a = RigidMotion::Random(random);
    const RigidMotion motion_b = both_move ? RigidMotion::Random(random) : RigidMotion{};
    const PointSpeedBound speed_a = motion_a.Bound(X_WA, use_direction);
    const PointSpeedBound speed_b = motion_b.Bound(X_WB, use_direction);
    const double s0 = 0.3 * std::abs(gauss(random));
    const math::RigidTransform X_startA = motion_a.At(X_WA, s0), X_startB = motion_b.At(X_WB, s0);
    if (CalcDistanceBound(model.geometry(0), X_startA, model.geometry(1), X_startB, 0).upper <=
        floor)
      continue;
    const auto bound = CalcAdvanceBound(model.geometry(0), X_startA, speed_a, model.geometry(1),
                                        X_startB, speed_b, floor, 0.25);
    ASSERT_FALSE(bound.colliding);
    ASSERT_GE(bound.step, 0);
    const double step = std::min(bound.step, 10.0);
    ++tested;
    for (int k = 1; k <= 200; ++k) {
      const double s = step * k / 200;
      const auto d = CalcDistanceBound(model.geometry(0), motion_a.At(X_startA, s),
                                       model.geometry(1), motion_b.At(X_startB, s), 0);
      ASSERT_GE(d.upper, floor * (1 - 1e-9))
          << "trial " << trial << ": certified step " << bound.step << " but at s = " << s
          << " the distance is " << d.upper;
    }
  }
  EXPECT_GT(tested, trials / 4);
}

TEST(AdvanceBound, PlainSpeedCertificatesHold) {
  CheckCertificates(geometry::MakeBoxMesh({0.02, 0.02, 0.02}),
                    geometry::MakeBoxMesh({0.15, 0.005, 0.005}), false, 1);
}

TEST(AdvanceBound, DirectionalCertificatesHoldForBoxes) {
  CheckCertificates(geometry::MakeBoxMesh({0.02, 0.02, 0.02}),
                    geometry::MakeBoxMesh({0.15, 0.005, 0.005}), true, 2);
}

TEST(AdvanceBound, DirectionalCertificatesHoldForSpheres) {
  CheckCertificates(geometry::MakeSphereMesh(0.01, 12, 6), geometry::MakeSphereMesh(0.02, 16, 8),
                    true, 3, 150);
}

// Fewer trials and coarser spheres than above: the dense sampling is slow in the sanitizer build.
TEST(AdvanceBound, CertificatesHoldWhenBothBodiesMove) {
  CheckCertificates(geometry::MakeBoxMesh({0.02, 0.02, 0.02}),
                    geometry::MakeBoxMesh({0.15, 0.005, 0.005}), true, 4, 120, true);
  CheckCertificates(geometry::MakeSphereMesh(0.01, 8, 4), geometry::MakeSphereMesh(0.02, 10, 5),
                    true, 5, 60, true);
}

// A bar tilted 10° over a plate, its low end 1 mm up and hinged there, turning down: the low end
// barely moves and the high end, 14 mm up, closes fast, on triangles as long as the bar. A bound
// per triangle (its fastest point against the 1 mm gap) certifies 5 % of the real time to
// contact; per-corner bounds (the far corners have room to spare) certify about twice that. Not
// more: the plate's diagonal edge gives separating planes tilted across the bar's bottom edge,
// behind which the far corners have no extra room.
TEST(AdvanceBound, StepsNearContactAreNotFarTooShort) {
  const CollisionModel model(TwoBodies(geometry::MakeBoxMesh({0.08, 0.01, 0.01}),
                                       geometry::MakeBoxMesh({0.3, 0.3, 0.01})));
  const math::RigidTransform X_WPlate = math::RigidTransform::Identity();  // top face at z = 5 mm
  const math::Vector3 p_BarHinge(-0.04, 0, 0);  // centre of the bar's low end face
  math::RigidTransform X_WBar = math::RigidTransform::Identity();
  X_WBar.linear() = Eigen::AngleAxisd(-10 * M_PI / 180, math::Vector3::UnitY()).toRotationMatrix();
  const math::Vector3 p_BarLowCorner(-0.04, 0, -0.005);
  X_WBar.translation() = math::Vector3(0, 0, 0.006) - X_WBar.linear() * p_BarLowCorner;
  const math::Vector3 p_WHinge = X_WBar * p_BarHinge;
  auto at = [&](double s) {  // turned by s rad about the world y axis through the hinge
    math::RigidTransform X = X_WBar;
    const math::Matrix3 R = Eigen::AngleAxisd(s, math::Vector3::UnitY()).toRotationMatrix();
    X.linear() = R * X_WBar.linear();
    X.translation() = p_WHinge + R * (X_WBar.translation() - p_WHinge);
    return X;
  };
  const double floor = 2.5e-5;
  auto distance = [&](double s) {
    return CalcDistanceBound(model.geometry(0), at(s), model.geometry(1), X_WPlate, 0).upper;
  };
  double lo = 0, hi = 0.5;  // the bar is flat at 10° = 0.17 rad
  ASSERT_GT(distance(lo), floor);
  ASSERT_LT(distance(hi), floor);
  for (int i = 0; i < 60; ++i) (distance((lo + hi) / 2) > floor ? lo : hi) = (lo + hi) / 2;
  const double exact = lo;

  PointSpeedBound speed;
  PointSpeedBound::Rotation hinge;
  hinge.rate = 1;
  hinge.point_B = p_BarHinge;
  hinge.axis_B = math::Vector3::UnitY();
  speed.rotations.push_back(hinge);
  speed.angular_speed = 1;
  const auto bound = CalcAdvanceBound(model.geometry(0), X_WBar, speed, model.geometry(1), X_WPlate,
                                      PointSpeedBound{}, floor, 0.25);
  EXPECT_LE(bound.step, exact);
  EXPECT_GE(bound.step, 0.08 * exact) << "certified " << bound.step << " rad of " << exact;
}

}  // namespace
}  // namespace graspsim::collision
