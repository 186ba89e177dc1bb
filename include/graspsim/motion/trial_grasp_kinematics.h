// The grasp map and hand Jacobian of a finished grasp trial: the bridge from a trial's contacts
// on the object (owned by it) to grasp::CalcGraspKinematics, which needs to know which link of
// the hand each contact is on and where the hand stood.
#pragma once

#include <vector>

#include "graspsim/grasp/grasp_map.h"
#include "graspsim/motion/grasp_trial.h"

namespace graspsim::motion {

/// The contacts of `object_contacts` (owned by the object) whose other body is the palm or a
/// link of robot `hand`, each with that link. Contacts with any other body (an arm the hand is
/// mounted on, an obstacle) are left out: the hand's DOFs cannot push through them.
std::vector<grasp::HandContact> HandContactsOf(
    const Scene& scene, int hand, const std::vector<collision::Contact>& object_contacts);

/// G and J_h of trial `result` of robot `hand` on world body `object`, which stands where the
/// scene's initial state puts it (a trial does not move the object).
grasp::GraspKinematics CalcTrialGraspKinematics(const Scene& scene, int hand, int object,
                                                const GraspTrialResult& result);

}  // namespace graspsim::motion
