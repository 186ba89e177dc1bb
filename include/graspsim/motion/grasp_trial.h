// One grasp trial as a planner or a batch runs it: open the hand (or set its DOFs), place it,
// approach along its approach direction to contact, auto-grasp, collect contacts. A batch runs
// many trials on threads that share one immutable Scene, each with its own state.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "graspsim/grasp/grasp_quality.h"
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

struct GraspTrialResult;
/// Grades a finished trial (sets result->quality): the caller chooses how, the trial only calls
/// it, on the trial's own thread, so a batch evaluates quality in parallel too.
using TrialQualityHook = std::function<void(const Scene&, GraspTrialResult*)>;

struct GraspTrialOptions {
  double approach_distance = 0;  ///< m; 0: no approach
  MotionOptions motion;
  /// Called at the end of every trial that succeeded (ok), timed as quality_ms; none: no
  /// quality. Must be safe to call from several threads at once.
  TrialQualityHook evaluate_quality;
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
  std::vector<std::vector<double>> joint_values;  ///< [chain][joint]
  /// Per DOF, which breakaway joints slipped and where (the hand's state beside dof_values).
  std::vector<multibody::BreakawayState> breakaway;
  math::RigidTransform X_WPalm = math::RigidTransform::Identity();  ///< after the approach
  /// Where every collision body ended up (indexed like the CollisionModel): the fingers'
  /// poses that soft-finger analysis fits their surfaces at.
  std::vector<math::RigidTransform> X_WCollisionBody;
  std::optional<grasp::GraspQuality> quality;  ///< as the quality hook set it
  double approach_ms = 0, autograsp_ms = 0, quality_ms = 0, total_ms = 0;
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
