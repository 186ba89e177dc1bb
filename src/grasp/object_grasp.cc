#include "graspsim/grasp/object_grasp.h"

#include <string>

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

GraspContacts ObjectGraspFromContacts(const std::vector<collision::Contact>& contacts,
                                      const multibody::BodyModel& object,
                                      const math::RigidTransform& X_WB,
                                      const std::vector<TouchingBody>& fingers,
                                      const SoftFingerOptions& options) {
  if (fingers.size() != contacts.size())
    throw InputError("soft fingers: " + std::to_string(contacts.size()) + " contacts but " +
                     std::to_string(fingers.size()) + " touching bodies");
  GraspContacts grasp = ObjectGraspFromContacts(contacts, object, X_WB);
  const SoftFingerSurface object_surface{object.mesh.get(), X_WB, object.youngs_modulus};
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const TouchingBody& finger = fingers[i];
    if (!finger.body)
      throw InputError("soft fingers: contact " + std::to_string(i) + " has no body");
    const SoftFingerSurface finger_surface{finger.body->mesh.get(), finger.X_WB,
                                           finger.body->youngs_modulus};
    // The limit is a length: metres, like the object frame's positions.
    grasp.contacts[i].torsion =
        CalcSoftFingerTorsion(contacts[i].p_W, contacts[i].p_other_W, contacts[i].nhat_W,
                              contacts[i].mu_static, object_surface, finger_surface, options);
  }
  return grasp;
}

}  // namespace graspsim::grasp
