// Rigid motion to first contact, against geometry whose answer is known.
#include <gtest/gtest.h>

#include <cmath>

#include "graspsim/motion/motion.h"
#include "test_worlds.h"

namespace graspsim::motion {
namespace {

using multibody::BodyRole;
using testing::Add;
using testing::At;
using testing::MakeBody;

constexpr double kThreshold = 1e-4;

// A 20 mm cube (body 0, free) and whatever obstacle the test adds.
multibody::World CubeWorld() {
  multibody::World world;
  Add(&world,
      MakeBody("cube", geometry::MakeBoxMesh({0.02, 0.02, 0.02}), BodyRole::kGraspable, "wood"),
      At(0, 0, 0));
  return world;
}

double GapAlongX(const SceneState& state, double obstacle_face_x) {
  return obstacle_face_x - (state.world.X_WBody[0].translation().x() + 0.01);
}

TEST(MoveBodyTo, StopsAtFirstContactWithinHalfTheThreshold) {
  auto world = CubeWorld();
  Add(&world,
      MakeBody("wall", geometry::MakeBoxMesh({0.01, 0.1, 0.1}), BodyRole::kObstacle, "stone"),
      At(0.05, 0, 0));  // its face at x = 45 mm: the cube may travel 35 mm
  Scene scene(std::move(world));
  auto state = MakeSceneState(scene, scene.initial_state());
  const auto result = MoveBodyTo(scene, &state, 0, At(0.1, 0, 0));
  EXPECT_EQ(result.status, MotionStatus::kContact);
  const double gap = GapAlongX(state, 0.045);
  EXPECT_GT(gap, 0);
  EXPECT_LE(gap, kThreshold / 2);
  EXPECT_NEAR(result.fraction, (0.035 - gap) / 0.1, 1e-12);
  EXPECT_TRUE(FindCollisions(scene, state).empty());
  ASSERT_FALSE(state.contacts.empty());
  for (const auto& contact : state.contacts) EXPECT_LE(contact.distance, kThreshold);
  // Friction from wood on stone (reference §4).
  EXPECT_DOUBLE_EQ(state.contacts.front().mu_static, 0.6);
}

TEST(MoveBodyTo, DoesNotTunnelThroughAThinPlate) {
  auto world = CubeWorld();
  Add(&world,
      MakeBody("foil", geometry::MakeBoxMesh({0.0002, 0.1, 0.1}), BodyRole::kObstacle, "metal"),
      At(0.05, 0, 0));
  Scene scene(std::move(world));
  auto state = MakeSceneState(scene, scene.initial_state());
  // One call, 200 mm: a stepping scheme with 5 mm steps would jump the 0.2 mm foil.
  const auto result = MoveBodyTo(scene, &state, 0, At(0.2, 0, 0));
  EXPECT_EQ(result.status, MotionStatus::kContact);
  const double gap = GapAlongX(state, 0.0499);
  EXPECT_GT(gap, 0);
  EXPECT_LE(gap, kThreshold / 2);
}

TEST(MoveBodyTo, RotationStopsWhenTheCornerTouches) {
  multibody::World world;
  // A 100 × 10 × 10 mm bar about the origin turning 90° about z sweeps its ends through a circle
  // of radius √(50² + 5²) mm; a post 30 mm from the axis on the y axis stops it.
  Add(&world,
      MakeBody("bar", geometry::MakeBoxMesh({0.1, 0.01, 0.01}), BodyRole::kGraspable, "wood"),
      At(0, 0, 0));
  Add(&world,
      MakeBody("post", geometry::MakeBoxMesh({0.01, 0.01, 0.1}), BodyRole::kObstacle, "wood"),
      At(-0.005, 0.03, 0));  // spans x ∈ [−10, 0] mm, y ∈ [25, 35] mm
  Scene scene(std::move(world));
  auto state = MakeSceneState(scene, scene.initial_state());
  math::RigidTransform target = math::RigidTransform::Identity();
  target.linear() = Eigen::AngleAxisd(M_PI / 2, math::Vector3::UnitZ()).toRotationMatrix();
  const auto result = MoveBodyTo(scene, &state, 0, target);
  EXPECT_EQ(result.status, MotionStatus::kContact);
  EXPECT_TRUE(FindCollisions(scene, state).empty());
  // The post's corner (0, 25 mm) is at (25 sin θ, 25 cos θ) mm in the bar's frame: it meets the
  // bar's top face y = 5 mm when cos θ = 0.2 (before the bar's end reaches the post, at
  // tan θ = 10). The corner closes on the face at 25 sin θ mm/rad, so a gap below 0.05 mm is
  // less than 2.1 mrad of turn short of it, and never past it.
  const double angle = Eigen::AngleAxisd(state.world.X_WBody[0].linear()).angle();
  const double touching = std::acos(0.2);
  EXPECT_LT(angle, touching);
  EXPECT_GT(angle, touching - kThreshold / 2 / (0.025 * std::sin(touching)));
}

TEST(MoveBodyTo, AContactThatWouldBePushedIntoBlocksTheMove) {
  auto world = CubeWorld();
  Add(&world,
      MakeBody("wall", geometry::MakeBoxMesh({0.01, 0.1, 0.1}), BodyRole::kObstacle, "stone"),
      At(0.05, 0, 0));
  Scene scene(std::move(world));
  auto state = MakeSceneState(scene, scene.initial_state());
  ASSERT_EQ(MoveBodyTo(scene, &state, 0, At(0.1, 0, 0)).status, MotionStatus::kContact);
  const auto X_before = state.world.X_WBody[0];
  const auto pushed = MoveBodyTo(scene, &state, 0, At(0.1, 0, 0));
  EXPECT_EQ(pushed.status, MotionStatus::kBlocked);
  EXPECT_TRUE(state.world.X_WBody[0].isApprox(X_before, 0));
  // Sliding along the wall or backing off is allowed.
  const auto back = MoveBodyTo(scene, &state, 0, At(0, 0, 0));
  EXPECT_EQ(back.status, MotionStatus::kReached);
  EXPECT_TRUE(state.contacts.empty());
}

TEST(MoveBodyTo, RefusesToStartInCollision) {
  auto world = CubeWorld();
  Add(&world,
      MakeBody("wall", geometry::MakeBoxMesh({0.01, 0.1, 0.1}), BodyRole::kObstacle, "stone"),
      At(0.012, 0, 0));
  Scene scene(std::move(world));
  auto state = MakeSceneState(scene, scene.initial_state());
  const auto result = MoveBodyTo(scene, &state, 0, At(-0.1, 0, 0));
  EXPECT_EQ(result.status, MotionStatus::kStartsInCollision);
  EXPECT_EQ(result.fraction, 0);
  EXPECT_TRUE(state.world.X_WBody[0].isApprox(At(0, 0, 0)));
}

TEST(MoveBodyTo, ReachesAFreeTarget) {
  Scene scene(CubeWorld());
  auto state = MakeSceneState(scene, scene.initial_state());
  const auto result = MoveBodyTo(scene, &state, 0, At(0.3, 0.1, 0));
  EXPECT_EQ(result.status, MotionStatus::kReached);
  EXPECT_TRUE(state.world.X_WBody[0].isApprox(At(0.3, 0.1, 0)));
  EXPECT_EQ(MoveBodyTo(scene, &state, 7, At(0, 0, 0)).status, MotionStatus::kRefused);
}

}  // namespace
}  // namespace graspsim::motion
