#include "graspsim/motion/trial_grasp_kinematics.h"

namespace graspsim::motion {

std::vector<grasp::HandContact> HandContactsOf(
    const Scene& scene, int hand, const std::vector<collision::Contact>& object_contacts) {
  std::vector<grasp::HandContact> out;
  for (const auto& contact : object_contacts) {
    const collision::BodyRef& ref = scene.collision().ref(contact.other);
    if (ref.kind == collision::BodyRef::Kind::kRobotPalm && ref.index == hand)
      out.push_back({contact, {-1, 0}});
    else if (ref.kind == collision::BodyRef::Kind::kRobotLink && ref.index == hand)
      out.push_back({contact, {ref.chain, ref.link}});
  }
  return out;
}

grasp::GraspKinematics CalcTrialGraspKinematics(const Scene& scene, int hand, int object,
                                                const GraspTrialResult& result) {
  const auto& model = *scene.world().robots.at(hand).model;
  multibody::RobotState state;
  state.dof_values = result.dof_values;
  state.breakaway = result.breakaway;
  if (state.breakaway.size() != model.dofs.size())
    state.breakaway = multibody::MakeDefaultState(model).breakaway;
  multibody::RobotPoses poses;
  multibody::CalcRobotPoses(model, state, result.X_WPalm, &poses);
  const auto& body = *scene.world().bodies.at(object).model;
  const math::Vector3 p_WCom =
      scene.initial_state().X_WBody.at(object) * body.mass_properties.p_BBcm_B;
  return grasp::CalcGraspKinematics(HandContactsOf(scene, hand, result.object_contacts), model,
                                    state, poses, p_WCom);
}

}  // namespace graspsim::motion
