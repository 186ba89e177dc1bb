// Reachability (motion/reachability.h) of hand poses for the Obelix platform in the living room
// (worlds/obelix_livingroom.xml). The truth of a "reachable" answer is checked independently:
// the state it returns puts the hand at the pose by forward kinematics, and the collision model
// finds nothing interpenetrating anywhere in the room.
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "graspsim/common/error.h"
#include "graspsim/io/graspit_files.h"
#include "graspsim/io/mesh_reader.h"
#include "graspsim/io_inventor/inventor_reader.h"
#include "graspsim/motion/reachability.h"
#include "test_samples.h"

namespace graspsim::motion {
namespace {

constexpr int kXr4000 = 0, kBarrett = 2;

const Scene& LivingRoom() {
  static const Scene* scene = [] {
    io_inventor::RegisterInventorReaders(io::MeshReaderRegistry::Global());
    return new Scene(io::LoadWorldFile(testing::SourceDir() / "worlds/obelix_livingroom.xml"));
  }();
  return *scene;
}

// The palm at p_W with its approach direction (palm +z) pointing along approach_W.
math::RigidTransform HandAt(const math::Vector3& p_W, const math::Vector3& approach_W) {
  math::RigidTransform X = math::RigidTransform::Identity();
  X.linear() = Eigen::Quaterniond::FromTwoVectors(math::Vector3::UnitZ(), approach_W.normalized())
                   .toRotationMatrix();
  X.translation() = p_W;
  return X;
}

void ExpectReachedWithoutCollision(const Scene& scene, const ReachResult& result,
                                   const math::RigidTransform& X_WHand) {
  ASSERT_TRUE(result.reachable) << result.reason;
  EXPECT_TRUE(result.reason.empty());
  EXPECT_TRUE(result.collisions.empty());
  const auto poses = multibody::CalcWorldPoses(scene.world(), result.state);
  const auto& X = poses.robots[kBarrett].X_WPalm;
  EXPECT_LT((X.translation() - X_WHand.translation()).norm(), 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(X.linear() * X_WHand.linear().transpose()).angle(), 1e-9);
  SceneState check;
  check.world = result.state;
  UpdatePoses(scene, &check);
  EXPECT_TRUE(FindCollisions(scene, check).empty());
}

TEST(Reachability, APoseBesideTheHandIsReachedByTheArmAlone) {
  const Scene& scene = LivingRoom();
  const auto& state = scene.initial_state();
  const auto X0 = multibody::CalcWorldPoses(scene.world(), state).robots[kBarrett].X_WPalm;
  math::RigidTransform X_WHand = X0;
  X_WHand.translation() += math::Vector3(0.05, 0.15, 0.1);
  const ReachResult result = CalcReach(scene, state, kBarrett, X_WHand);
  ExpectReachedWithoutCollision(scene, result, X_WHand);
  EXPECT_EQ(result.levels_used, 1);
  EXPECT_EQ(result.state.robots[kXr4000].dof_values, state.robots[kXr4000].dof_values);
  EXPECT_EQ(result.configurations_tried, 1);
}

TEST(Reachability, AHandOverTheDinnerTableNeedsTheBaseToDrive) {
  const Scene& scene = LivingRoom();
  const auto& state = scene.initial_state();
  // Above the table top (740 mm) near its long edge, palm down; 3 m from where Obelix stands.
  const math::RigidTransform X_WHand = HandAt({1.3, 5.75, 0.95}, {0, 0, -1});
  const ReachResult result = CalcReach(scene, state, kBarrett, X_WHand);
  ExpectReachedWithoutCollision(scene, result, X_WHand);
  EXPECT_EQ(result.levels_used, 2);
  EXPECT_NE(result.state.robots[kXr4000].dof_values, state.robots[kXr4000].dof_values);
  // With the base held, the arm alone cannot get there.
  ReachOptions arm_only;
  arm_only.ik.levels = 1;
  const ReachResult held = CalcReach(scene, state, kBarrett, X_WHand, arm_only);
  EXPECT_FALSE(held.reachable);
  EXPECT_EQ(held.configurations_reaching, 0);
  EXPECT_NE(held.reason.find("out of reach"), std::string::npos) << held.reason;
}

TEST(Reachability, AHandBehindTheWallIsFreeButTheArmWouldPassThroughTheWall) {
  const Scene& scene = LivingRoom();
  // Outside the room: the wall at y ∈ [−100, 0] mm lies between the hand and any base position.
  const math::RigidTransform X_WHand = HandAt({2.5, -0.3, 1.0}, {0, 0, -1});
  const ReachResult result = CalcReach(scene, scene.initial_state(), kBarrett, X_WHand);
  EXPECT_FALSE(result.reachable);
  EXPECT_GT(result.configurations_reaching, 0);
  EXPECT_NE(result.reason.find("collides"), std::string::npos) << result.reason;
  ASSERT_FALSE(result.collisions.empty());
  bool wall = false;
  for (const auto& [a, b] : result.collisions) wall = wall || a == "walls" || b == "walls";
  EXPECT_TRUE(wall) << result.reason;
}

TEST(Reachability, AHandInsideAnObstacleIsRefusedAtOnce) {
  const Scene& scene = LivingRoom();
  // In the middle of the sofa table's top (1300 + 500, 1300 + 300, 450 mm).
  const math::RigidTransform X_WHand = HandAt({1.8, 1.6, 0.44}, {0, 0, -1});
  const ReachResult result = CalcReach(scene, scene.initial_state(), kBarrett, X_WHand);
  EXPECT_FALSE(result.reachable);
  EXPECT_EQ(result.configurations_tried, 0);
  EXPECT_NE(result.reason.find("Barrett itself collides"), std::string::npos) << result.reason;
  EXPECT_NE(result.reason.find("sofa_table"), std::string::npos) << result.reason;
}

TEST(Reachability, ARootRobotIsOnlyChecked) {
  const Scene& scene = LivingRoom();
  math::RigidTransform X_WBase = scene.initial_state().X_WRobot[kXr4000];
  X_WBase.translation() += math::Vector3(-0.4, 0.3, 0);
  const ReachResult result = CalcReach(scene, scene.initial_state(), kXr4000, X_WBase);
  ASSERT_TRUE(result.reachable) << result.reason;
  EXPECT_TRUE(result.carriers.empty());
  EXPECT_TRUE(result.state.X_WRobot[kXr4000].isApprox(X_WBase, 1e-12));
}

TEST(Reachability, BadRequestsThrow) {
  const Scene& scene = LivingRoom();
  math::RigidTransform nan = math::RigidTransform::Identity();
  nan.translation().x() = std::nan("");
  EXPECT_THROW(CalcReach(scene, scene.initial_state(), kBarrett, nan), InputError);
  EXPECT_THROW(CalcReach(scene, scene.initial_state(), 9, math::RigidTransform::Identity()),
               InputError);
}

// Random hand poses over the room: whatever the answer, it must be true. A reachable answer is
// checked as above; an unreachable one must name its cause.
TEST(Reachability, RandomPosesInTheRoomGetTrueAnswers) {
  const Scene& scene = LivingRoom();
  std::mt19937 random(14);
  std::uniform_real_distribution<double> x(0.3, 4.7), y(0.3, 8.7), z(0.3, 1.6), u(-1, 1);
  int reachable = 0, colliding = 0, hand_colliding = 0, out_of_reach = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const math::RigidTransform X_WHand =
        HandAt({x(random), y(random), z(random)}, {u(random), u(random), u(random) - 0.5});
    ReachOptions options;
    options.configurations = 16;
    const ReachResult result = CalcReach(scene, scene.initial_state(), kBarrett, X_WHand, options);
    if (result.reachable) {
      ++reachable;
      ExpectReachedWithoutCollision(scene, result, X_WHand);
    } else if (result.configurations_tried == 0) {
      ++hand_colliding;
      EXPECT_FALSE(result.collisions.empty());
    } else if (result.configurations_reaching > 0) {
      ++colliding;
      EXPECT_FALSE(result.collisions.empty());
    } else {
      ++out_of_reach;
      EXPECT_NE(result.reason.find("out of reach"), std::string::npos) << result.reason;
    }
  }
  // Seed 14 gives 20 reachable, 2 with the hand in an obstacle, 18 below what the arm on its
  // 1.53 m shoulder reaches (the closest configurations found were 35–555 mm short).
  RecordProperty("reachable", reachable);
  RecordProperty("platform_collides", colliding);
  RecordProperty("hand_collides", hand_colliding);
  RecordProperty("out_of_reach", out_of_reach);
  EXPECT_GT(reachable, 10);
  EXPECT_GT(out_of_reach, 0);
}

}  // namespace
}  // namespace graspsim::motion
