// What `grasp` and `batch` print about one grasp trial, worked out once from the trial's result
// so that the text and JSON outputs cannot disagree.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "graspsim/motion/grasp_trial.h"

namespace graspsim::cli {

/// A hand–object contact, as the object owns it (normal into the object).
struct TrialContact {
  std::string hand_body;     ///< the hand's collision body: <Robot>Base or <Robot>_chain<c>_link<l>
  std::optional<int> chain;  ///< the hand's chain (finger) and link; none for the palm
  std::optional<int> link;
  std::string object_body;
  const collision::Contact* on_object = nullptr;  ///< points into the trial result
};

struct TrialReport {
  const motion::GraspTrialResult* result = nullptr;
  /// The stages' outcomes; none when the trial ended before the stage ran (a hand that starts in
  /// collision, no approach asked for, a failed approach).
  std::optional<motion::MotionStatus> approach;
  std::optional<motion::MotionStatus> autograsp;
  std::vector<TrialContact> contacts;
  /// Contacts per hand body that has any, in the hand's body order (palm first).
  std::vector<std::pair<std::string, int>> contacts_per_link;
  int fingers_touching = 0;  ///< chains of the hand with a contact
};

/// `result` must outlive the report.
TrialReport MakeTrialReport(const motion::Scene& scene, int hand,
                            const motion::GraspTrialOptions& options,
                            const motion::GraspTrialResult& result);

}  // namespace graspsim::cli
