// Every hand of our library, and GraspIt!'s sample hands, closes and opens without
// interpenetrating anything, within its DOF ranges, and every world with a hand and an object
// grasps it with at least two fingers.
#include <gtest/gtest.h>

#include <set>

#include "graspsim/io/graspit_files.h"
#include "graspsim/io/mesh_reader.h"
#include "graspsim/io_inventor/inventor_reader.h"
#include "graspsim/motion/grasp_trial.h"
#include "motion_checks.h"
#include "test_samples.h"

namespace graspsim::motion {
namespace {

void CloseAndOpen(const std::filesystem::path& robot_file) {
  SCOPED_TRACE(robot_file.string());
  Scene scene(io::LoadFileAsWorld(robot_file));
  auto state = MakeSceneState(scene, scene.initial_state());
  const auto& model = *scene.world().robots[0].model;
  state.world.robots[0].dof_values = OpenDofValues(model);
  UpdatePoses(scene, &state);
  FindAllContacts(scene, &state);
  ASSERT_TRUE(FindCollisions(scene, state).empty());
  const auto grasp = AutoGrasp(scene, &state, 0);
  EXPECT_TRUE(grasp.status == MotionStatus::kReached || grasp.status == MotionStatus::kContact)
      << ToString(grasp.status) << ": " << grasp.message;
  testing::ExpectLegalState(scene, state);
  // Something closed: a DOF that auto-grasp drives has moved.
  bool moved = false;
  for (size_t i = 0; i < model.dofs.size(); ++i)
    moved |= model.dofs[i].default_velocity != 0 &&
             state.world.robots[0].dof_values[i] != OpenDofValues(model)[i];
  EXPECT_TRUE(moved);
  const auto open = AutoOpen(scene, &state, 0);
  EXPECT_TRUE(open.status == MotionStatus::kReached || open.status == MotionStatus::kContact)
      << ToString(open.status) << ": " << open.message;
  testing::ExpectLegalState(scene, state);
}

TEST(HandMotionLibrary, EveryHandOfOurLibraryClosesAndOpensLegally) {
  int hands = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(graspsim::testing::SourceDir() / "models/robots")) {
    const auto file = entry.path() / (entry.path().filename().string() + ".xml");
    if (!io::LoadRobotFile(file).is_hand()) continue;
    CloseAndOpen(file);
    ++hands;
  }
  EXPECT_EQ(hands, 6);  // two grippers, Barrett, DLR, Robonaut, Rutgers
}

TEST(HandMotionLibrary, GraspItSampleHandsCloseAndOpenLegally) {
  const auto samples = graspsim::testing::SamplesDir();
  if (samples.empty()) GTEST_SKIP() << "GraspIt! sample files not found";
  io_inventor::RegisterInventorReaders(io::MeshReaderRegistry::Global());
  for (const char* hand : {"Barrett", "DLR"})
    CloseAndOpen(samples / "models/robots" / hand / (std::string(hand) + ".xml"));
}

TEST(HandMotionLibrary, EveryWorldWithAHandAndAnObjectGrasps) {
  for (const char* name :
       {"barrett_mug.xml", "dlr_mug.xml", "gripper_mug.xml", "barrett_glass_dynamics.xml"}) {
    SCOPED_TRACE(name);
    Scene scene(io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds" / name));
    const auto& world = scene.world();
    int hand = -1, object = -1;
    for (size_t r = 0; r < world.robots.size() && hand < 0; ++r)
      if (world.robots[r].model->is_hand()) hand = static_cast<int>(r);
    for (size_t b = 0; b < world.bodies.size() && object < 0; ++b)
      if (world.bodies[b].role == multibody::BodyRole::kGraspable) object = static_cast<int>(b);
    ASSERT_GE(hand, 0);
    ASSERT_GE(object, 0);
    auto state = MakeSceneState(scene, scene.initial_state());
    HandPose pose;
    pose.X_WPalm = state.poses.robots[hand].X_WPalm;
    pose.dofs = scene.initial_state().robots[hand].dof_values;
    GraspTrialOptions options;
    // A hand mounted on an arm moves through the arm (issue 6): no approach for it.
    options.approach_distance = world.FindParentConnection(hand) ? 0 : 0.1;
    const auto result = RunGraspTrial(scene, hand, object, pose, options, &state);
    EXPECT_TRUE(result.ok) << result.error;
    std::set<int> fingers;
    for (const auto& contact : result.object_contacts)
      fingers.insert(scene.collision().ref(contact.other).chain);
    fingers.erase(-1);
    EXPECT_GE(fingers.size(), 2u);
    EXPECT_TRUE(FindCollisions(scene, state).empty());
  }
}

}  // namespace
}  // namespace graspsim::motion
