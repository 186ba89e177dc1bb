// `graspsim-cli batch`: its JSON object (one result per pose and a summary, SI units) and its
// text summary (one line per pose). Both are built in memory from the same reports.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "grasp_setup.h"
#include "json_values.h"
#include "trial_report.h"

namespace graspsim::cli {

/// Everything the outputs of one `batch` run need. reports[i] points into results[i]: fill
/// results first and do not copy the run.
struct BatchRun {
  const std::string& file;
  const std::string& poses_file;
  const GraspSetup& setup;
  const motion::GraspTrialOptions& options;
  std::vector<motion::GraspTrialResult> results;
  std::vector<TrialReport> reports;
  int threads = 1;
  double wall_ms = 0;         ///< the whole batch, as a user waits for it
  bool soft_fingers = false;  ///< graded with soft-finger contacts (--soft-fingers)
};

/// Median of the trials' total times (ms), none for an empty batch.
std::optional<double> MedianTotalMilliseconds(const BatchRun& run);

Json BatchJson(const BatchRun& run);
std::string BatchText(const BatchRun& run);

}  // namespace graspsim::cli
