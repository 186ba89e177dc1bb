// The bridge from found contacts to grasp analysis: collision contacts owned by the object
// (normals into it) become GraspContacts in the object's own frame B, with the object's centre
// of mass as torque origin and its max radius as torque scale (GraspIt!'s choice, §7.1), so that
// the quality does not depend on where the object stands in the world.
#pragma once

#include <vector>

#include "graspsim/collision/contacts.h"
#include "graspsim/grasp/contact_wrenches.h"
#include "graspsim/grasp/soft_finger.h"
#include "graspsim/multibody/body.h"

namespace graspsim::grasp {

/// `contacts` must be owned by the object placed at X_WB; each keeps its contact frame (X_WC)
/// and µs. Throws InputError when the body has no positive max radius.
GraspContacts ObjectGraspFromContacts(const std::vector<collision::Contact>& contacts,
                                      const multibody::BodyModel& object,
                                      const math::RigidTransform& X_WB);

/// A body touching the object (a finger link), placed where it was when the contacts were found.
struct TouchingBody {
  const multibody::BodyModel* body = nullptr;
  math::RigidTransform X_WB = math::RigidTransform::Identity();
};

/// ObjectGraspFromContacts with soft fingers (§5.6): contact i, touched by fingers[i], gets the
/// torsional friction limit CalcSoftFingerTorsion computes from the object's and the finger's
/// meshes and moduli (frictionless contacts stay point contacts). Throws InputError when the
/// counts differ or a body has no mesh.
GraspContacts ObjectGraspFromContacts(const std::vector<collision::Contact>& contacts,
                                      const multibody::BodyModel& object,
                                      const math::RigidTransform& X_WB,
                                      const std::vector<TouchingBody>& fingers,
                                      const SoftFingerOptions& options);

}  // namespace graspsim::grasp
