// Robots mounted on robots (multibody/platform_kinematics.h) on the Obelix platform of
// worlds/obelix_livingroom.xml (XR4000 → PUMA 560 → Barrett) and on GraspIt!'s own
// barrettGlassDyn.xml (Barrett on a PUMA): the truth is forward kinematics — after a move the
// mounted base must sit where it was asked to, wherever the solver went.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "graspsim/common/error.h"
#include "graspsim/io/graspit_files.h"
#include "graspsim/io/mesh_reader.h"
#include "graspsim/io_inventor/inventor_reader.h"
#include "graspsim/multibody/platform_kinematics.h"
#include "test_samples.h"

namespace graspsim::multibody {
namespace {

constexpr int kXr4000 = 0, kPuma = 1, kBarrett = 2;

World LoadObelix() {
  io_inventor::RegisterInventorReaders(io::MeshReaderRegistry::Global());
  return io::LoadWorldFile(testing::SourceDir() / "worlds/obelix_livingroom.xml");
}

math::RigidTransform PalmPose(const World& world, int robot) {
  return CalcWorldPoses(world.model, world.state).robots[robot].X_WPalm;
}

math::RigidTransform Moved(const math::RigidTransform& X, const math::Vector3& dp,
                           const math::Vector3& axis, double angle) {
  math::RigidTransform moved = X;
  moved.translation() += dp;
  moved.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix() * X.linear();
  return moved;
}

// Where the world puts robot r's base, against where it was asked to be.
void ExpectBaseAt(const World& world, int robot, const math::RigidTransform& X_WTarget,
                  double tolerance) {
  const math::RigidTransform X = PalmPose(world, robot);
  EXPECT_LT((X.translation() - X_WTarget.translation()).norm(), tolerance);
  EXPECT_LT(Eigen::AngleAxisd(X.linear() * X_WTarget.linear().transpose()).angle(), tolerance);
}

void ExpectSameState(const WorldState& a, const WorldState& b) {
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (size_t r = 0; r < a.robots.size(); ++r) {
    EXPECT_EQ(a.robots[r].dof_values, b.robots[r].dof_values) << "robot " << r;
    EXPECT_TRUE(a.X_WRobot[r].isApprox(b.X_WRobot[r], 0)) << "robot " << r;
  }
}

TEST(PlatformKinematics, CarriersOfTheObelixRobots) {
  const World world = LoadObelix();
  EXPECT_TRUE(CalcCarriers(world.model, kXr4000).empty());
  const auto puma = CalcCarriers(world.model, kPuma);
  ASSERT_EQ(puma.size(), 1u);
  EXPECT_EQ(puma[0].robot, kXr4000);
  const auto barrett = CalcCarriers(world.model, kBarrett);
  ASSERT_EQ(barrett.size(), 2u);
  EXPECT_EQ(barrett[0].robot, kPuma);
  EXPECT_EQ(barrett[1].robot, kXr4000);
  EXPECT_NEAR(barrett[0].X_EndChild.translation().z(), 0.17505, 1e-12);
  EXPECT_THROW(CalcCarriers(world.model, 3), InputError);
}

TEST(PlatformKinematics, MovingTheBarrettMovesThePumaAndKeepsTheMountAttached) {
  World world = LoadObelix();
  const WorldState before = world.state;
  // The world has the arm almost stretched out (the hand about 1 m from the shoulder): move the
  // hand in toward the PUMA's base, and turn it.
  const math::RigidTransform X_WTarget =
      Moved(PalmPose(world, kBarrett), {0.08, 0.20, 0.05}, {1, 2, 0.5}, 0.35);
  const BaseMoveResult result = SetRobotBasePose(world.model, &world.state, kBarrett, X_WTarget);
  ASSERT_TRUE(result.moved) << result.reason;
  EXPECT_EQ(result.ik.levels_used, 1);
  EXPECT_EQ(result.ik.solver, "PUMA 560 closed form");
  EXPECT_LT(result.attachment_error, 1e-9);
  EXPECT_LT(result.attachment_orientation_error, 1e-9);
  ExpectBaseAt(world, kBarrett, X_WTarget, 1e-9);
  // The PUMA moved, the base under it and the hand's own fingers did not.
  EXPECT_NE(world.state.robots[kPuma].dof_values, before.robots[kPuma].dof_values);
  EXPECT_EQ(world.state.robots[kXr4000].dof_values, before.robots[kXr4000].dof_values);
  EXPECT_EQ(world.state.robots[kBarrett].dof_values, before.robots[kBarrett].dof_values);
  // The state's palm pose of the mounted hand is kept in step with the kinematics.
  EXPECT_TRUE(world.state.X_WRobot[kBarrett].isApprox(PalmPose(world, kBarrett), 1e-12));
  for (size_t d = 0; d < world.model.robots[kPuma].model->dofs.size(); ++d) {
    const DofModel& dof = world.model.robots[kPuma].model->dofs[d];
    EXPECT_GE(world.state.robots[kPuma].dof_values[d], dof.min_value);
    EXPECT_LE(world.state.robots[kPuma].dof_values[d], dof.max_value);
  }
}

TEST(PlatformKinematics, ABarrettPoseOutOfThePumasReachIsRefusedAndNothingMoves) {
  World world = LoadObelix();
  const WorldState before = world.state;
  const math::RigidTransform X_WTarget =
      Moved(PalmPose(world, kBarrett), {2.5, 0.0, 0.0}, {0, 0, 1}, 0.0);
  const BaseMoveResult result = SetRobotBasePose(world.model, &world.state, kBarrett, X_WTarget);
  EXPECT_FALSE(result.moved);
  EXPECT_NE(result.reason.find("Barrett"), std::string::npos) << result.reason;
  EXPECT_NE(result.reason.find("Puma560"), std::string::npos) << result.reason;
  ExpectSameState(world.state, before);
}

TEST(PlatformKinematics, MovingThePumaBaseDrivesTheXr4000AndTheBarrettFollows) {
  World world = LoadObelix();
  const WorldPoses before = CalcWorldPoses(world.model, world.state);
  const math::RigidTransform X_PumaBarrett =
      before.robots[kPuma].X_WPalm.inverse() * before.robots[kBarrett].X_WPalm;
  // The XR4000 drives x, y and a turn about the vertical.
  const math::RigidTransform X_WTarget =
      Moved(before.robots[kPuma].X_WPalm, {0.6, -0.4, 0.0}, {0, 0, 1}, 0.5);
  const BaseMoveResult result = SetRobotBasePose(world.model, &world.state, kPuma, X_WTarget);
  ASSERT_TRUE(result.moved) << result.reason;
  EXPECT_LT(result.attachment_error, 1e-9);
  ExpectBaseAt(world, kPuma, X_WTarget, 1e-9);
  const WorldPoses after = CalcWorldPoses(world.model, world.state);
  EXPECT_TRUE((after.robots[kPuma].X_WPalm.inverse() * after.robots[kBarrett].X_WPalm)
                  .isApprox(X_PumaBarrett, 1e-12));
  // A tilt is beyond a planar base: refused, nothing moves.
  const WorldState kept = world.state;
  const BaseMoveResult tilt = SetRobotBasePose(world.model, &world.state, kPuma,
                                               Moved(X_WTarget, {0, 0, 0}, {1, 0, 0}, 0.2));
  EXPECT_FALSE(tilt.moved);
  EXPECT_NE(tilt.reason.find("XR4000"), std::string::npos) << tilt.reason;
  ExpectSameState(world.state, kept);
}

TEST(PlatformKinematics, TwoLevelsCarryTheBarrettBeyondTheArmsReach) {
  World world = LoadObelix();
  const WorldState before = world.state;
  const math::RigidTransform X_WTarget =
      Moved(PalmPose(world, kBarrett), {1.8, 1.2, -0.1}, {0, 1, 1}, 0.6);
  PlatformIkOptions options;
  options.levels = 2;
  const BaseMoveResult result =
      SetRobotBasePose(world.model, &world.state, kBarrett, X_WTarget, options);
  ASSERT_TRUE(result.moved) << result.reason;
  EXPECT_EQ(result.ik.levels_used, 2);
  ASSERT_EQ(result.ik.carriers.size(), 2u);
  EXPECT_EQ(result.ik.carriers[0].robot, kPuma);
  EXPECT_EQ(result.ik.carriers[1].robot, kXr4000);
  EXPECT_LT(result.attachment_error, 1e-9);
  ExpectBaseAt(world, kBarrett, X_WTarget, 1e-9);
  EXPECT_NE(world.state.robots[kXr4000].dof_values, before.robots[kXr4000].dof_values);
}

// Targets made by forward kinematics from random configurations are reachable by construction:
// the arm alone finds every one (closed form); the whole platform finds those that also move
// the base.
TEST(PlatformKinematics, RandomReachableBasePosesAreReachedToFkPrecision) {
  const World loaded = LoadObelix();
  std::mt19937 random(6);
  auto random_dofs = [&](const RobotModel& model) {
    std::vector<double> values(model.dofs.size());
    for (size_t d = 0; d < values.size(); ++d)
      values[d] = std::uniform_real_distribution<double>(model.dofs[d].min_value,
                                                         model.dofs[d].max_value)(random);
    return values;
  };
  const RobotModel& puma = *loaded.model.robots[kPuma].model;
  const RobotModel& xr4000 = *loaded.model.robots[kXr4000].model;
  int arm_converged = 0, platform_converged = 0;
  constexpr int kTrials = 100;
  for (int trial = 0; trial < kTrials; ++trial) {
    World world = loaded;
    World posed = loaded;
    posed.state.robots[kPuma].dof_values = random_dofs(puma);
    const math::RigidTransform arm_target = PalmPose(posed, kBarrett);
    const BaseMoveResult arm = SetRobotBasePose(world.model, &world.state, kBarrett, arm_target);
    if (arm.moved) {
      ++arm_converged;
      EXPECT_LT(arm.attachment_error, 1e-9);
      EXPECT_LT(arm.attachment_orientation_error, 1e-9);
    }

    world = loaded;
    // Keep the base within a few metres: the XR4000's 100 m travel would make most targets
    // a straight drive.
    std::vector<double> base = loaded.state.robots[kXr4000].dof_values;
    base[0] += std::uniform_real_distribution<double>(-2, 2)(random);
    base[1] += std::uniform_real_distribution<double>(-2, 2)(random);
    base[2] = std::uniform_real_distribution<double>(xr4000.dofs[2].min_value,
                                                     xr4000.dofs[2].max_value)(random);
    posed.state.robots[kXr4000].dof_values = base;
    const math::RigidTransform platform_target = PalmPose(posed, kBarrett);
    PlatformIkOptions options;
    options.levels = 2;
    const BaseMoveResult platform =
        SetRobotBasePose(world.model, &world.state, kBarrett, platform_target, options);
    if (platform.moved) {
      ++platform_converged;
      EXPECT_LT(platform.attachment_error, 1e-9);
      EXPECT_LT(platform.attachment_orientation_error, 1e-9);
    }
  }
  EXPECT_EQ(arm_converged, kTrials);
  EXPECT_GE(platform_converged, kTrials * 95 / 100);
  RecordProperty("platform_converged", platform_converged);
}

TEST(PlatformKinematics, ARootRobotIsPlacedDirectly) {
  World world = LoadObelix();
  const math::RigidTransform X_WTarget = Moved(PalmPose(world, kXr4000), {1, 2, 0}, {0, 0, 1}, 1.0);
  const BaseMoveResult result = SetRobotBasePose(world.model, &world.state, kXr4000, X_WTarget);
  ASSERT_TRUE(result.moved);
  EXPECT_TRUE(result.ik.carriers.empty());
  ExpectBaseAt(world, kXr4000, X_WTarget, 1e-12);
  ExpectBaseAt(
      world, kBarrett,
      X_WTarget * (PalmPose(LoadObelix(), kXr4000).inverse() * PalmPose(LoadObelix(), kBarrett)),
      1e-9);
}

TEST(PlatformKinematics, BadRequestsThrowAndChangeNothing) {
  World world = LoadObelix();
  const WorldState before = world.state;
  math::RigidTransform nan = PalmPose(world, kBarrett);
  nan.translation().x() = std::nan("");
  EXPECT_THROW(SetRobotBasePose(world.model, &world.state, kBarrett, nan), InputError);
  EXPECT_THROW(SetRobotBasePose(world.model, &world.state, 7, nan), InputError);
  EXPECT_THROW(SetRobotBasePose(world.model, &world.state, -1, PalmPose(world, 0)), InputError);
  ExpectSameState(world.state, before);
}

TEST(PlatformKinematics, GraspItsBarrettOnThePumaSample) {
  GRASPSIM_REQUIRE_SAMPLES(samples);
  io_inventor::RegisterInventorReaders(io::MeshReaderRegistry::Global());
  World world = io::LoadWorldFile(samples / "worlds/barrettGlassDyn.xml");
  ASSERT_EQ(world.model.robots.size(), 2u);
  const math::RigidTransform X_WTarget =
      Moved(PalmPose(world, 1), {-0.05, 0.04, 0.06}, {0, 1, 0}, -0.3);
  const BaseMoveResult result = SetRobotBasePose(world.model, &world.state, 1, X_WTarget);
  ASSERT_TRUE(result.moved) << result.reason;
  EXPECT_LT(result.attachment_error, 1e-9);
  ExpectBaseAt(world, 1, X_WTarget, 1e-9);
}

}  // namespace
}  // namespace graspsim::multibody
