// Auto-grasp, auto-open and approach of real hands: our library's and GraspIt!'s sample Barrett.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <thread>

#include "graspsim/io/graspit_files.h"
#include "graspsim/io/mesh_reader.h"
#include "graspsim/io_inventor/inventor_reader.h"
#include "graspsim/motion/grasp_trial.h"
#include "graspsim/motion/motion.h"
#include "motion_checks.h"
#include "test_samples.h"
#include "test_worlds.h"

namespace graspsim::motion {
namespace {

using collision::BodyRef;

// Chains of `robot` with a link touching world body `object`.
std::set<int> FingersTouching(const Scene& scene, const SceneState& state, int robot, int object) {
  std::set<int> chains;
  for (const auto& contact : state.contacts) {
    const auto& ref = scene.collision().ref(contact.body);
    if (ref.kind == BodyRef::Kind::kRobotLink && ref.index == robot &&
        contact.other == scene.world_body(object))
      chains.insert(ref.chain);
  }
  return chains;
}

// Every contact within the threshold, nothing interpenetrating, DOFs inside their ranges.
TEST(AutoGrasp, OurBarrettApproachesAndClosesOnTheMug) {
  Scene scene(io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_mug.xml"));
  auto state = MakeSceneState(scene, scene.initial_state());
  ASSERT_TRUE(state.contacts.empty());
  const auto approach = ApproachToContact(scene, &state, 0, 0.25);
  EXPECT_EQ(approach.status, MotionStatus::kContact);
  EXPECT_GT(approach.fraction, 0);
  EXPECT_LT(approach.fraction, 1);
  testing::ExpectLegalState(scene, state);
  const auto grasp = AutoGrasp(scene, &state, 0);
  EXPECT_EQ(grasp.status, MotionStatus::kContact);
  testing::ExpectLegalState(scene, state);
  EXPECT_GE(FingersTouching(scene, state, 0, 0).size(), 2u);
  // The spread DOF (default velocity 0) does not move.
  EXPECT_EQ(state.world.robots[0].dof_values[0], scene.initial_state().robots[0].dof_values[0]);
}

TEST(AutoGrasp, AutoOpenReleasesTheClutchAndOpensTheHand) {
  Scene scene(io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_mug.xml"));
  auto state = MakeSceneState(scene, scene.initial_state());
  ApproachToContact(scene, &state, 0, 0.25);
  AutoGrasp(scene, &state, 0);
  const auto open = AutoOpen(scene, &state, 0);
  EXPECT_NE(open.status, MotionStatus::kBlocked);
  testing::ExpectLegalState(scene, state);
  const auto& model = *scene.world().robots[0].model;
  const auto& robot = state.world.robots[0];
  for (size_t i = 1; i < model.dofs.size(); ++i) {
    EXPECT_NEAR(robot.dof_values[i], model.dofs[i].min_value, 1e-9) << "DOF " << i;
    for (const auto& held : robot.breakaway[i]) EXPECT_FALSE(held.has_value()) << "DOF " << i;
  }
}

// Finger 1 (chain 0) of our Barrett, with a cube set in the path of its proximal link: the
// proximal joint stops against it and the breakaway clutch lets the distal joint close on.
TEST(AutoGrasp, BreakawayKeepsClosingTheDistalJointWhenTheProximalLinkIsBlocked) {
  auto world =
      io::LoadFileAsWorld(graspsim::testing::SourceDir() / "models/robots/Barrett/Barrett.xml", {});
  const auto& model = *world.model.robots[0].model;
  // Where the middle of the proximal link is at DOF 1 = 0.6 rad, and where it moves then.
  auto probe = world.state;
  probe.robots[0].dof_values[1] = 0.6;
  const auto poses = multibody::CalcWorldPoses(world.model, probe);
  const auto& X_WLink = poses.robots[0].X_WLink[0][1];
  const auto& mesh = *model.chains[0].links[1].body.mesh;
  math::Vector3 centre = math::Vector3::Zero();
  for (const auto& p : mesh.vertices) centre += p;
  centre = X_WLink * (centre / static_cast<double>(mesh.vertices.size()));
  const math::RigidTransform X_WJoint = poses.robots[0].X_WLink[0][0];  // frame before joint 1
  const math::Vector3 closing =
      X_WJoint.linear().col(2).cross(centre - X_WJoint.translation()).normalized();
  testing::Add(&world,
               testing::MakeBody("stop", geometry::MakeBoxMesh({0.012, 0.012, 0.012}),
                                 multibody::BodyRole::kObstacle, "metal"),
               testing::At(0, 0, 0) * Eigen::Translation3d(centre + 0.02 * closing));
  Scene scene(std::move(world));
  auto state = MakeSceneState(scene, scene.initial_state());
  ASSERT_TRUE(FindCollisions(scene, state).empty());
  const auto grasp = AutoGrasp(scene, &state, 0);
  EXPECT_EQ(grasp.status, MotionStatus::kContact);
  testing::ExpectLegalState(scene, state);
  const int proximal = scene.link_body(0, 0, 1);
  EXPECT_FALSE(ContactsOn(state, proximal).empty());
  const auto& robot = state.world.robots[0];
  ASSERT_EQ(model.dofs[1].type, multibody::DofType::kBreakaway);
  ASSERT_EQ(robot.breakaway[1].size(), 2u);
  ASSERT_TRUE(robot.breakaway[1][0].has_value()) << "the proximal joint did not break away";
  const double proximal_q = *robot.breakaway[1][0];
  EXPECT_GT(proximal_q, 0.3);
  EXPECT_LT(proximal_q, 0.9);
  // The DOF went on past the proximal joint and the distal joint followed it (ratio 1/3).
  const auto q = multibody::CalcJointValues(model, robot);
  EXPECT_NEAR(q[0][1], proximal_q, 1e-12);
  EXPECT_GT(robot.dof_values[1], proximal_q + 0.3);
  EXPECT_NEAR(q[0][2], robot.dof_values[1] * model.dofs[1].static_ratios[1], 1e-12);
  // The other fingers, unblocked, closed fully (nothing to hold them) or on each other.
  EXPECT_GT(robot.dof_values[2], proximal_q + 0.3);
}

TEST(AutoGrasp, ParallelGripperClosesBothJawsOnTheMug) {
  Scene scene(io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/gripper_mug.xml"));
  auto state = MakeSceneState(scene, scene.initial_state());
  ASSERT_TRUE(FindCollisions(scene, state).empty());
  const auto grasp = AutoGrasp(scene, &state, 0);
  testing::ExpectLegalState(scene, state);
  EXPECT_EQ(grasp.status, MotionStatus::kContact);
  EXPECT_EQ(FingersTouching(scene, state, 0, 0).size(), 2u);
}

TEST(AutoGrasp, RejectsBadRequests) {
  Scene scene(io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_mug.xml"));
  auto state = MakeSceneState(scene, scene.initial_state());
  EXPECT_EQ(AutoGrasp(scene, &state, 3).status, MotionStatus::kRefused);
  const auto wrong = MoveDofsToContact(scene, &state, 0, {1, 2}, {1, 1});
  EXPECT_EQ(wrong.status, MotionStatus::kRefused);
  EXPECT_NE(wrong.message.find("4 DOFs"), std::string::npos) << wrong.message;
}

class SampleBarrett : public ::testing::Test {
 protected:
  void SetUp() override {
    samples_ = graspsim::testing::SamplesDir();
    if (samples_.empty()) GTEST_SKIP() << "GraspIt! sample files not found";
    io_inventor::RegisterInventorReaders(io::MeshReaderRegistry::Global());
  }
  std::filesystem::path samples_;
};

TEST_F(SampleBarrett, ClosesOnThePlannerMugWithAtLeastTwoFingers) {
  Scene scene(io::LoadWorldFile(samples_ / "worlds/plannerMug.xml"));
  auto state = MakeSceneState(scene, scene.initial_state());
  ASSERT_TRUE(FindCollisions(scene, state).empty());
  const auto grasp = AutoGrasp(scene, &state, 0);
  EXPECT_EQ(grasp.status, MotionStatus::kContact);
  testing::ExpectLegalState(scene, state);
  EXPECT_GE(FingersTouching(scene, state, 0, 0).size(), 2u);
}

TEST(GraspTrial, PlacesAndApproachesWithAHandMountedOnAnArmThroughTheArmsKinematics) {
  Scene scene(
      io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_glass_dynamics.xml"));
  auto state = MakeSceneState(scene, scene.initial_state());
  const math::RigidTransform X_WHeld = state.poses.robots[1].X_WPalm;
  HandPose pose;
  pose.X_WPalm = X_WHeld;
  pose.X_WPalm.translation().x() += 3;  // far beyond the PUMA's reach
  auto result = RunGraspTrial(scene, 1, 3, pose, {}, &state);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("Puma560"), std::string::npos) << result.error;

  // Backed off 30 mm along the approach direction and approached again: the arm carries the
  // hand down the approach line until the fingers meet the glass.
  const auto& hand = *scene.world().robots[1].model;
  const math::Vector3 approach_W = X_WHeld.linear() * hand.approach.direction_Palm;
  pose.X_WPalm = X_WHeld;
  pose.X_WPalm.translation() -= 0.03 * approach_W;
  GraspTrialOptions options;
  options.approach_distance = 0.1;
  result = RunGraspTrial(scene, 1, 3, pose, options, &state);
  ASSERT_TRUE(result.ok) << result.error;
  EXPECT_EQ(result.approach, MotionStatus::kContact);
  const math::Vector3 travelled = result.X_WPalm.translation() - pose.X_WPalm.translation();
  EXPECT_GT(travelled.dot(approach_W), 0.005);
  // Between waypoints 5 mm apart the arm moves straight in joint space: the hand leaves the line
  // by micrometres (measured 5.7 µm), well inside a tenth of the contact threshold.
  EXPECT_LT((travelled - travelled.dot(approach_W) * approach_W).norm(), 1e-5);
  EXPECT_TRUE(result.X_WPalm.linear().isApprox(X_WHeld.linear(), 1e-4));
  testing::ExpectLegalState(scene, state);
}

TEST(GraspTrial, ReportsAHandThatStartsInCollision) {
  Scene scene(io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_mug.xml"));
  auto state = MakeSceneState(scene, scene.initial_state());
  HandPose pose;
  pose.X_WPalm = scene.initial_state().X_WBody[0];  // palm inside the mug
  const auto result = RunGraspTrial(scene, 0, 0, pose, {}, &state);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("starts in collision"), std::string::npos) << result.error;
}

TEST(GraspBatch, ThreadsGiveTheSameResultsAsOneThread) {
  Scene scene(io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_mug.xml"));
  std::vector<HandPose> poses;
  for (int i = 0; i < 6; ++i) {
    HandPose pose;
    pose.X_WPalm = scene.initial_state().X_WRobot[0];
    pose.X_WPalm.translation().z() += 0.004 * i;
    poses.push_back(pose);
  }
  GraspTrialOptions options;
  options.approach_distance = 0.25;
  const auto one = RunGraspBatch(scene, 0, 0, poses, options, 1);
  const auto two = RunGraspBatch(scene, 0, 0, poses, options, 2);
  ASSERT_EQ(one.size(), poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(one[i].ok, two[i].ok);
    EXPECT_EQ(one[i].dof_values, two[i].dof_values);
    EXPECT_EQ(one[i].object_contacts.size(), two[i].object_contacts.size());
  }
}

TEST(GraspBatch, TheQualityHookRunsOnceForEachSuccessfulTrialAndIsTimed) {
  Scene scene(io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_mug.xml"));
  std::vector<HandPose> poses(4);
  for (auto& pose : poses) pose.X_WPalm = scene.initial_state().X_WRobot[0];
  // The last pose is far from the mug: the trial misses it and must not be graded.
  poses.back().X_WPalm.translation().x() += 1;
  GraspTrialOptions options;
  options.approach_distance = 0.25;
  std::atomic<int> calls{0};
  options.evaluate_quality = [&calls](const Scene&, GraspTrialResult* result) {
    ++calls;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    grasp::GraspQuality quality;
    quality.points = static_cast<int>(result->object_contacts.size());
    result->quality = quality;
  };
  const auto results = RunGraspBatch(scene, 0, 0, poses, options, 2);
  int ok = 0;
  for (const auto& result : results) {
    if (!result.ok) {
      EXPECT_FALSE(result.quality);
      EXPECT_EQ(result.quality_ms, 0);
      continue;
    }
    ++ok;
    ASSERT_TRUE(result.quality);
    EXPECT_EQ(result.quality->points, static_cast<int>(result.object_contacts.size()));
    EXPECT_GE(result.quality_ms, 2);
    EXPECT_GE(result.total_ms, result.quality_ms);
  }
  EXPECT_EQ(ok, 3);
  EXPECT_FALSE(results.back().ok);
  EXPECT_EQ(calls.load(), ok);
}

}  // namespace
}  // namespace graspsim::motion
