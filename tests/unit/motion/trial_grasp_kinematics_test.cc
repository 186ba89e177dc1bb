#include "graspsim/motion/trial_grasp_kinematics.h"

#include <gtest/gtest.h>

#include "graspsim/io/graspit_files.h"
#include "test_samples.h"

namespace graspsim::motion {
namespace {

// The Barrett closing on the mug: every contact on the mug is the hand's, and each row block of
// J_h is the contact point's velocity (moving with its link) in the contact frame, as central
// differences of the DOF values give it — with the breakaway state of the trial held.
TEST(TrialGraspKinematics, BarrettOnTheMugMatchesFiniteDifferences) {
  Scene scene(io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_mug.xml"));
  auto state = MakeSceneState(scene, scene.initial_state());
  HandPose pose;
  pose.X_WPalm = scene.initial_state().X_WRobot[0];
  pose.dofs = scene.initial_state().robots[0].dof_values;
  GraspTrialOptions options;
  options.approach_distance = 0.25;
  const auto result = RunGraspTrial(scene, 0, 0, pose, options, &state);
  ASSERT_TRUE(result.ok) << result.error;
  const auto contacts = HandContactsOf(scene, 0, result.object_contacts);
  ASSERT_EQ(contacts.size(), result.object_contacts.size());
  ASSERT_GE(contacts.size(), 3u);
  const auto g = CalcTrialGraspKinematics(scene, 0, 0, result);
  const auto& hand = *scene.world().robots[0].model;
  ASSERT_EQ(g.J_h.rows(), static_cast<int>(3 * contacts.size()));
  ASSERT_EQ(g.J_h.cols(), static_cast<int>(hand.dofs.size()));
  // Centre of mass of the mug in the world.
  const auto& mug = *scene.world().bodies[0].model;
  EXPECT_LT((g.p_WCom - scene.initial_state().X_WBody[0] * mug.mass_properties.p_BBcm_B).norm(),
            1e-12);

  multibody::RobotState robot;
  robot.dof_values = result.dof_values;
  robot.breakaway = result.breakaway;
  multibody::RobotPoses poses;
  multibody::CalcRobotPoses(hand, robot, result.X_WPalm, &poses);
  const double h = 1e-6;
  for (size_t i = 0; i < contacts.size(); ++i) {
    const auto& link = contacts[i].link;
    ASSERT_GE(link.chain, 0);  // the Barrett's palm does not touch the mug here
    const math::RigidTransform& X_WL = poses.X_WLink[link.chain][link.link];
    const math::Vector3 p_L = X_WL.inverse() * contacts[i].contact.p_W;
    for (size_t d = 0; d < hand.dofs.size(); ++d) {
      auto plus = robot, minus = robot;
      plus.dof_values[d] += h;
      minus.dof_values[d] -= h;
      multibody::RobotPoses pp, pm;
      multibody::CalcRobotPoses(hand, plus, result.X_WPalm, &pp);
      multibody::CalcRobotPoses(hand, minus, result.X_WPalm, &pm);
      const math::Vector3 v =
          (pp.X_WLink[link.chain][link.link] * p_L - pm.X_WLink[link.chain][link.link] * p_L) /
          (2 * h);
      EXPECT_LT((g.J_h.block<3, 1>(3 * i, d) - g.R_WC[i].transpose() * v).norm(), 1e-7)
          << "contact " << i << " dof " << d;
    }
  }
}

}  // namespace
}  // namespace graspsim::motion
