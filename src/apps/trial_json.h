// JSON pieces of a grasp trial that `grasp --json` and `batch --json` both print (docs/cli.md).
#pragma once

#include "json_values.h"
#include "trial_report.h"

namespace graspsim::cli {

/// "reached", "contact", ... or null when the stage did not run.
Json StatusJson(const std::optional<motion::MotionStatus>& status);
/// The error string, or null when the trial succeeded.
Json ErrorJson(const motion::GraspTrialResult& result);
/// {"<hand body>": count, ...} over the hand bodies that touch the object.
Json ContactsPerLinkJson(const TrialReport& report);
/// [[q, ...] per chain]
Json JointsJson(const motion::GraspTrialResult& result);
/// {"approach", "autograsp", "quality", "total"} in milliseconds; quality is 0 until grasp
/// analysis exists.
Json TimesJson(const motion::GraspTrialResult& result);

}  // namespace graspsim::cli
