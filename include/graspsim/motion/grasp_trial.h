// One grasp trial as a planner or a batch runs it: open the hand (or set its DOFs), place it,
// approach along its approach direction to contact, auto-grasp, collect contacts. A batch runs
// many trials on threads that share one immutable Scene, each with its own state.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "graspsim/motion/motion.h"

namespace graspsim::motion {

/// DOF values of a hand wide open: each DOF at the end auto-grasp moves away from (its min when
/// its default velocity is positive, its max when negative), a DOF that auto-grasp does not move
/// (default velocity 0) at its default value.
std::vector<double> OpenDofValues(const multibody::RobotModel& hand);

struct HandPose {
  math::RigidTransform X_WPalm = math::RigidTransform::Identity();
  std::optional<std::vector<double>> dofs;  ///< none: the hand open
};

struct GraspTrialOptions {
  double approach_distance = 0;  ///< m; 0: no approach
  MotionOptions motion;
};

struct GraspTrialResult {
  bool ok = false;
  std::string error;  ///< why not ok: starts in collision, missed the object, bad DOFs, ...
  MotionStatus approach = MotionStatus::kReached;
  MotionStatus grasp = MotionStatus::kReached;
  /// Contacts between the hand and the object, owned by the object (the side grasp analysis
  /// uses); their mates on the hand's links follow from MateOf.
  std::vector<collision::Contact> object_contacts;
  std::vector<double> dof_values;
  std::vector<std::vector<double>> joint_values;                    ///< [chain][joint]
  math::RigidTransform X_WPalm = math::RigidTransform::Identity();  ///< after the approach
  double approach_ms = 0, autograsp_ms = 0, total_ms = 0;
  int distance_queries = 0;
};

/// Runs one trial of hand `hand` on world body `object` from the scene's initial state (state is
/// scratch space, reused between trials to avoid allocations).
GraspTrialResult RunGraspTrial(const Scene& scene, int hand, int object, const HandPose& pose,
                               const GraspTrialOptions& options, SceneState* state);

/// Runs the trials on `threads` threads (0: one per core); results in pose order. `progress`, if
/// given, is called from the worker threads after each trial with the number finished.
std::vector<GraspTrialResult> RunGraspBatch(const Scene& scene, int hand, int object,
                                            const std::vector<HandPose>& poses,
                                            const GraspTrialOptions& options, int threads,
                                            const std::function<void(int done)>& progress = {});

}  // namespace graspsim::motion
