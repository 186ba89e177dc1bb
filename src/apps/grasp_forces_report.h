// `grasp --forces`: after the auto-grasp, the grasp force optimisation against the object's
// weight (contact forces, DOF torques) and the grasp's manipulability, as JSON and as text.
#pragma once

#include <string>
#include <vector>

#include "graspsim/grasp/grasp_forces.h"
#include "graspsim/grasp/manipulability.h"
#include "graspsim/motion/trial_grasp_kinematics.h"
#include "json_values.h"

namespace graspsim::cli {

struct ForcesReport {
  std::vector<grasp::HandContact> contacts;  ///< the hand's contacts on the object
  grasp::GraspKinematics kinematics;
  grasp::ObjectWrench external = grasp::ObjectWrench::Zero();
  std::vector<double> max_effort;  ///< per DOF, N·m or N; 0: unlimited
  grasp::GraspForces forces;
  grasp::Manipulability manipulability;
  std::vector<bool> prismatic;  ///< per DOF
};

/// The report for trial `result` of robot `hand` on world body `object`, the load being the
/// object's weight; cone edges as the quality's.
ForcesReport MakeForcesReport(const motion::Scene& scene, int hand, int object,
                              const motion::GraspTrialResult& result);

Json ForcesJson(const ForcesReport& report);
std::string ForcesText(const ForcesReport& report);

}  // namespace graspsim::cli
