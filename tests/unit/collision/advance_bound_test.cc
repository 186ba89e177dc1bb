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

void CheckCertificates(const geometry::TriangleMesh& moving, const geometry::TriangleMesh& fixed,
                       bool use_direction, uint64_t seed, int trials = 400) {
  const CollisionModel model(TwoBodies(moving, fixed));
  std::mt19937_64 random(seed);
  std::normal_distribution<double> gauss;
  const double floor = 2.5e-5;
  int tested = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const math::RigidTransform X_WA = RandomPose(random, 0.04);
    const math::RigidTransform X_WB = math::RigidTransform::Identity();
    if (CalcCollision(model.geometry(0), X_WA, model.geometry(1), X_WB)) continue;
    // Motion per unit s: velocity v of A's origin and angular velocity w about it.
    const math::Vector3 v(gauss(random), gauss(random), gauss(random));
    const math::Vector3 w = 3 * math::Vector3(gauss(random), gauss(random), gauss(random));
    PointSpeedBound speed;
    speed.linear = 0.1 * v.norm();
    if (use_direction) speed.linear_direction = v.normalized();
    speed.linear_fixed_in_world = true;
    speed.angular_speed = w.norm();
    PointSpeedBound::Rotation rotation;
    rotation.rate = w.norm();
    rotation.axis_B = X_WA.linear().transpose() * w.normalized();  // fixed: turning about w
    speed.rotations.push_back(rotation);
    // The bound is set once for the whole path and queried later, at a turned pose.
    const double s0 = 0.3 * std::abs(gauss(random));
    math::RigidTransform X_start = X_WA;
    X_start.linear() =
        Eigen::AngleAxisd(s0 * w.norm(), w.normalized()).toRotationMatrix() * X_WA.linear();
    X_start.translation() += s0 * 0.1 * v;
    if (CalcDistanceBound(model.geometry(0), X_start, model.geometry(1), X_WB, 0).upper <= floor)
      continue;
    const auto bound = CalcAdvanceBound(model.geometry(0), X_start, speed, model.geometry(1), X_WB,
                                        PointSpeedBound{}, floor, 0.25);
    ASSERT_FALSE(bound.colliding);
    ASSERT_GE(bound.step, 0);
    const double step = std::min(bound.step, 10.0);
    ++tested;
    for (int k = 1; k <= 200; ++k) {
      const double s = step * k / 200;
      math::RigidTransform X = X_start;
      X.linear() =
          Eigen::AngleAxisd(s * w.norm(), w.normalized()).toRotationMatrix() * X_start.linear();
      X.translation() = X_start.translation() + s * 0.1 * v;
      const auto d = CalcDistanceBound(model.geometry(0), X, model.geometry(1), X_WB, 0);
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

}  // namespace
}  // namespace graspsim::collision
