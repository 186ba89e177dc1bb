#include "graspsim/motion/trial_grasp_kinematics.h"

namespace graspsim::motion {

std::vector<grasp::HandContact> HandContactsOf(
    const Scene& scene, int hand, const std::vector<collision::Contact>& object_contacts) {
  const auto& model = *scene.world().robots.at(hand).model;
  std::vector<grasp::HandContact> out;
  for (const auto& contact : object_contacts) {
    if (contact.other == scene.palm_body(hand)) {
      out.push_back({contact, {-1, 0}});
      continue;
    }
    bool found = false;
    for (int c = 0; c < static_cast<int>(model.chains.size()) && !found; ++c)
      for (int l = 0; l < static_cast<int>(model.chains[c].links.size()) && !found; ++l)
        if (scene.link_body(hand, c, l) == contact.other) {
          out.push_back({contact, {c, l}});
          found = true;
        }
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
