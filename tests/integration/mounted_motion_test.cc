// Motion of robots mounted on robots (motion::MoveRobotTo through the parent's inverse
// kinematics) on the Obelix platform in the living room: the base follows its straight path,
// stops at the first contact, and a target out of the parent's reach moves nothing.
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "graspsim/io/graspit_files.h"
#include "graspsim/io/mesh_reader.h"
#include "graspsim/io_inventor/inventor_reader.h"
#include "graspsim/motion/motion.h"
#include "graspsim/multibody/platform_kinematics.h"
#include "motion_checks.h"
#include "test_samples.h"

namespace graspsim::motion {
namespace {

constexpr int kXr4000 = 0, kPuma = 1, kBarrett = 2;

const Scene& LivingRoom() {
  static const Scene* scene = [] {
    io_inventor::RegisterInventorReaders(io::MeshReaderRegistry::Global());
    return new Scene(io::LoadWorldFile(testing::SourceDir() / "worlds/obelix_livingroom.xml"));
  }();
  return *scene;
}

TEST(MountedMotion, ThePumaBaseDrivesOnTheXr4000AndTheHandFollows) {
  const Scene& scene = LivingRoom();
  SceneState state = MakeSceneState(scene, scene.initial_state());
  const math::RigidTransform X_PumaHand =
      state.poses.robots[kPuma].X_WPalm.inverse() * state.poses.robots[kBarrett].X_WPalm;
  math::RigidTransform X_WTarget = state.poses.robots[kPuma].X_WPalm;
  X_WTarget.translation() += math::Vector3(-0.3, 0.2, 0);
  X_WTarget.linear() = Eigen::AngleAxisd(0.4, math::Vector3::UnitZ()) * X_WTarget.linear();
  const MotionResult result = MoveRobotTo(scene, &state, kPuma, X_WTarget);
  ASSERT_EQ(result.status, MotionStatus::kReached) << result.message;
  EXPECT_TRUE(state.poses.robots[kPuma].X_WPalm.isApprox(X_WTarget, 1e-9));
  EXPECT_TRUE((state.poses.robots[kPuma].X_WPalm.inverse() * state.poses.robots[kBarrett].X_WPalm)
                  .isApprox(X_PumaHand, 1e-12));
  EXPECT_NE(state.world.robots[kXr4000].dof_values,
            scene.initial_state().robots[kXr4000].dof_values);
  testing::ExpectLegalState(scene, state);
}

TEST(MountedMotion, TheHandCarriedIntoTheShelfStopsAtFirstContact) {
  const Scene& scene = LivingRoom();
  SceneState state = MakeSceneState(scene, scene.initial_state());
  // The hand at (2662, 4030, 1366) mm moved 2.4 m: beyond what the arm reaches, refused before
  // anything moves.
  math::RigidTransform far = state.poses.robots[kBarrett].X_WPalm;
  far.translation().x() += 2.4;
  const MotionResult refused = MoveRobotTo(scene, &state, kBarrett, far);
  EXPECT_EQ(refused.status, MotionStatus::kRefused);
  EXPECT_EQ(refused.fraction, 0);
  EXPECT_NE(refused.message.find("Puma560"), std::string::npos) << refused.message;
  EXPECT_EQ(state.world.robots[kPuma].dof_values, scene.initial_state().robots[kPuma].dof_values);

  // Drive the base in front of shelf3 (front face at x = 4647.5 mm, y 3710–4510 mm), hold the
  // hand there with its fingers toward the shelf, then carry it into the shelf.
  multibody::WorldState start = scene.initial_state();
  start.robots[kXr4000].dof_values[0] = 3.85;
  start.robots[kXr4000].dof_values[1] = 4.3;
  math::RigidTransform in_front = math::RigidTransform::Identity();
  in_front.linear() =
      Eigen::AngleAxisd(M_PI / 2, math::Vector3::UnitY()).toRotationMatrix();  // palm z → +x
  in_front.translation() = math::Vector3(4.3, 4.1, 1.2);
  ASSERT_TRUE(multibody::SetRobotBasePose(scene.world(), &start, kBarrett, in_front).moved);
  state = MakeSceneState(scene, start);
  ASSERT_TRUE(FindCollisions(scene, state).empty());
  math::RigidTransform into_shelf = in_front;
  into_shelf.translation().x() = 4.75;
  const MotionResult pushed = MoveRobotTo(scene, &state, kBarrett, into_shelf);
  ASSERT_EQ(pushed.status, MotionStatus::kContact) << pushed.message;
  EXPECT_GT(pushed.fraction, 0);
  EXPECT_LT(pushed.fraction, 1);
  bool touches_shelf = false;
  for (const auto& contact : state.contacts)
    touches_shelf = touches_shelf || scene.collision().name(contact.other) == "shelf3";
  EXPECT_TRUE(touches_shelf);
  testing::ExpectLegalState(scene, state);
}

}  // namespace
}  // namespace graspsim::motion
