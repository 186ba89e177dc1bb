// Seeded random moves of free bodies among obstacles: after every move nothing interpenetrates,
// every contact is within the threshold, and a move that stopped short stopped at a contact.
#include <gtest/gtest.h>

#include <random>

#include "graspsim/geometry/primitive_meshes.h"
#include "graspsim/motion/motion.h"
#include "random_poses.h"
#include "test_worlds.h"

namespace graspsim::motion {
namespace {

using multibody::BodyRole;

using graspsim::testing::RandomPose;

TEST(RandomMoves, NeverInterpenetrateAndContactsStayWithinTheThreshold) {
  multibody::World world;
  math::RigidTransform X = math::RigidTransform::Identity();
  // Free bodies 0–2 start far apart; obstacles: a thin plate, a sphere, a long bar.
  X.translation() = math::Vector3(-0.08, -0.08, 0);
  testing::Add(
      &world,
      testing::MakeBody("cube", geometry::MakeBoxMesh({0.02, 0.03, 0.015}), BodyRole::kGraspable),
      X);
  X.translation() = math::Vector3(0.08, -0.08, 0);
  testing::Add(
      &world,
      testing::MakeBody("ball", geometry::MakeSphereMesh(0.012, 24, 12), BodyRole::kGraspable), X);
  X.translation() = math::Vector3(-0.08, 0.08, 0);
  testing::Add(
      &world,
      testing::MakeBody("can", geometry::MakeCylinderMesh(0.01, 0.04, 20), BodyRole::kGraspable),
      X);
  X.translation() = math::Vector3(0, 0, 0);
  testing::Add(
      &world,
      testing::MakeBody("plate", geometry::MakeBoxMesh({0.12, 0.12, 0.0005}), BodyRole::kObstacle),
      X);
  X.translation() = math::Vector3(0.05, 0.05, 0.04);
  testing::Add(
      &world,
      testing::MakeBody("sphere", geometry::MakeSphereMesh(0.02, 32, 16), BodyRole::kObstacle), X);
  X.translation() = math::Vector3(0, -0.03, -0.04);
  testing::Add(
      &world,
      testing::MakeBody("bar", geometry::MakeBoxMesh({0.15, 0.005, 0.005}), BodyRole::kObstacle),
      X);
  Scene scene(std::move(world));
  auto state = MakeSceneState(scene, scene.initial_state());
  ASSERT_TRUE(FindCollisions(scene, state).empty());

  std::mt19937_64 random(4);
  std::uniform_int_distribution<int> which(0, 2);
  int contacts = 0, reached = 0, blocked = 0;
  for (int move = 0; move < 300; ++move) {
    const int body = which(random);
    const auto result = MoveBodyTo(scene, &state, body, RandomPose(random, 0.1));
    SCOPED_TRACE("move " + std::to_string(move) + ": " + ToString(result.status));
    ASSERT_NE(result.status, MotionStatus::kStartsInCollision);
    ASSERT_NE(result.status, MotionStatus::kFailsafe);
    ASSERT_TRUE(FindCollisions(scene, state).empty());
    for (const auto& contact : state.contacts) {
      ASSERT_GT(contact.distance, 0);
      ASSERT_LE(contact.distance, scene.contact_threshold());
    }
    if (result.status == MotionStatus::kContact) {
      ++contacts;
      // It stopped because something came within half the threshold of the moving body.
      bool touching = false;
      for (const auto& contact : state.contacts)
        touching |=
            contact.body == body && contact.distance <= scene.contact_threshold() / 2 + 1e-12;
      EXPECT_TRUE(touching);
    }
    reached += result.status == MotionStatus::kReached;
    blocked += result.status == MotionStatus::kBlocked;
  }
  // The random walk exercised every outcome.
  EXPECT_GT(contacts, 30);
  EXPECT_GT(reached, 10);
  EXPECT_GT(blocked, 0);
}

}  // namespace
}  // namespace graspsim::motion
