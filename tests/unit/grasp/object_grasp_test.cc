// From found contacts to quality: the object frame, and the Barrett closing on the mug of
// worlds/barrett_mug.xml through the motion API.
#include "graspsim/grasp/object_grasp.h"

#include <iostream>

#include <gtest/gtest.h>

#include "graspsim/common/error.h"
#include "graspsim/grasp/grasp_quality.h"
#include "graspsim/io/graspit_files.h"
#include "graspsim/motion/grasp_trial.h"
#include "test_samples.h"

namespace graspsim::grasp {
namespace {

using math::Vector3;

TEST(ObjectGrasp, ContactsAreExpressedInTheObjectFrame) {
  multibody::BodyModel object;
  object.mass_properties.p_BBcm_B = Vector3(0.01, 0, 0);
  object.mass_properties.max_radius = 0.05;
  const math::RigidTransform X_WB =
      math::MakeTranslation(Vector3(1, 2, 3)) * math::MakeAxisRotation(2, M_PI / 2);
  collision::Contact contact;
  contact.p_W = X_WB * Vector3(0.05, 0, 0);
  contact.nhat_W = X_WB.linear() * -Vector3::UnitX();
  contact.X_WC = collision::CalcContactFrame(contact.p_W, contact.nhat_W, X_WB);
  contact.mu_static = 0.4;
  const GraspContacts grasp = ObjectGraspFromContacts({contact}, object, X_WB);
  ASSERT_EQ(grasp.contacts.size(), 1u);
  EXPECT_TRUE(grasp.contacts[0].p_F.isApprox(Vector3(0.05, 0, 0), 1e-12));
  EXPECT_TRUE(grasp.contacts[0].nhat_F.isApprox(-Vector3::UnitX(), 1e-12));
  EXPECT_EQ(grasp.contacts[0].mu, 0.4);
  EXPECT_TRUE(grasp.p_FTorqueOrigin.isApprox(Vector3(0.01, 0, 0)));
  EXPECT_EQ(grasp.max_radius, 0.05);
  // The contact frame turns with the object: in B it is the frame §5.3 builds from B's x axis.
  ASSERT_TRUE(grasp.contacts[0].R_FC);
  EXPECT_TRUE(grasp.contacts[0].R_FC->isApprox(CalcContactAxes(-Vector3::UnitX()), 1e-12));
}

TEST(ObjectGrasp, ABodyWithoutMaxRadiusIsRefused) {
  multibody::BodyModel object;
  object.mass_properties.max_radius = 0;
  EXPECT_THROW(ObjectGraspFromContacts({}, object, math::RigidTransform::Identity()), InputError);
}

TEST(ObjectGrasp, BarrettOnTheMug) {
  const motion::Scene scene(
      io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_mug.xml"));
  const int hand = 0, object = 0;
  const auto& initial = scene.initial_state();
  motion::HandPose pose;
  pose.X_WPalm = initial.X_WRobot[hand];
  pose.dofs = initial.robots[hand].dof_values;
  motion::GraspTrialOptions options;
  options.approach_distance = 0.25;
  auto state = motion::MakeSceneState(scene, initial);
  const auto result = motion::RunGraspTrial(scene, hand, object, pose, options, &state);
  ASSERT_TRUE(result.ok) << result.error;

  const auto& body = *scene.world().bodies[object].model;
  const GraspContacts grasp =
      ObjectGraspFromContacts(result.object_contacts, body, initial.X_WBody[object]);
  GraspQualityOptions quality_options;
  quality_options.space.volume = true;
  const GraspQuality quality = EvaluateGrasp(grasp, quality_options);
  std::cout << "Barrett on the mug: " << grasp.contacts.size() << " contacts, µ "
            << grasp.contacts.at(0).mu << ", force closure " << quality.force_closure
            << ", epsilon " << quality.epsilon << ", volume " << *quality.volume << ", "
            << quality.facets << " facets" << (quality.problem.empty() ? "" : ", ")
            << quality.problem << "\n";
  RecordProperty("epsilon", std::to_string(quality.epsilon));
  EXPECT_TRUE(quality.epsilon == -1 || quality.epsilon > 0);
  EXPECT_EQ(quality.force_closure, quality.epsilon > 0);
  // With friction, several fingers on the mug give a full 6-D hull, force closure or not.
  EXPECT_GT(quality.facets, 0) << quality.problem;
  EXPECT_GT(*quality.volume, 0);

  // The quality is the object's: the same grasp seen in world coordinates (torques about the
  // centre of mass in W, contact frames from X_WC) gives the same ε (wrenches turn by R ⊕ R).
  GraspContacts world_grasp = grasp;
  world_grasp.p_FTorqueOrigin = initial.X_WBody[object] * body.mass_properties.p_BBcm_B;
  for (std::size_t i = 0; i < world_grasp.contacts.size(); ++i) {
    const auto& contact = result.object_contacts[i];
    world_grasp.contacts[i].p_F = contact.p_W;
    world_grasp.contacts[i].nhat_F = contact.nhat_W;
    world_grasp.contacts[i].R_FC = contact.X_WC.linear();
  }
  EXPECT_NEAR(EvaluateGrasp(world_grasp).epsilon, quality.epsilon, 1e-4);
}

}  // namespace
}  // namespace graspsim::grasp
