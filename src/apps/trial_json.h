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
/// {"gws": "L1", "cone_edges": 8, "force_closure", "epsilon", "volume", "worst_wrench",
/// "facets", "points"}, or null when the trial was not graded (it failed).
Json TrialQualityJson(const motion::GraspTrialResult& result);
/// [[q, ...] per chain]
Json JointsJson(const motion::GraspTrialResult& result);
/// {"approach", "autograsp", "quality", "total"} in milliseconds (0 for a stage that did not
/// run).
Json TimesJson(const motion::GraspTrialResult& result);

}  // namespace graspsim::cli
