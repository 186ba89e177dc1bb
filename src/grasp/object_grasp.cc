#include "graspsim/grasp/object_grasp.h"

#include "graspsim/common/error.h"

namespace graspsim::grasp {

GraspContacts ObjectGraspFromContacts(const std::vector<collision::Contact>& contacts,
                                      const multibody::BodyModel& object,
                                      const math::RigidTransform& X_WB) {
  const auto& mass = object.mass_properties;
  if (!(mass.max_radius > 0))
    throw InputError(InputLocation{object.source_file, 0, object.name},
                     "the body has no positive max radius, so torques cannot be scaled");
  const math::RigidTransform X_BW = X_WB.inverse();
  const math::Matrix3 R_BW = X_BW.linear();
  GraspContacts grasp;
  grasp.p_FTorqueOrigin = mass.p_BBcm_B;
  grasp.max_radius = mass.max_radius;
  for (const auto& contact : contacts) {
    GraspContact entry;
    entry.p_F = X_BW * contact.p_W;
    entry.nhat_F = (R_BW * contact.nhat_W).normalized();
    entry.mu = contact.mu_static;
    // The contact's own frame turns with the object, so it is fixed in B (§5.3).
    entry.R_FC = R_BW * contact.X_WC.linear();
    grasp.contacts.push_back(entry);
  }
  return grasp;
}

}  // namespace graspsim::grasp
