// `graspsim-cli grasp`: its JSON object (SI units, world frame) and its text summary (mm,
// degrees). Both are built in memory from one TrialReport.
#pragma once

#include <string>

#include "grasp_forces_report.h"
#include "grasp_setup.h"
#include "json_values.h"
#include "trial_report.h"

namespace graspsim::cli {

/// Everything the outputs of one `grasp` run need.
struct GraspRun {
  const std::string& file;
  const GraspSetup& setup;
  const motion::GraspTrialOptions& options;
  const motion::HandPose& start;
  TrialReport report;
  const ForcesReport* forces = nullptr;  ///< with --forces, when the trial succeeded
  bool forces_asked = false;
  bool soft_fingers = false;  ///< quality with soft-finger contacts (--soft-fingers)
};

Json GraspJson(const GraspRun& run);
std::string GraspText(const GraspRun& run);

}  // namespace graspsim::cli
