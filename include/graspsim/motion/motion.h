// Motion without interpenetration (reference §6): moving bodies and robot bases to first contact,
// DOF motion to contact with GraspIt!'s per-joint stop rules, auto-grasp with the Barrett
// breakaway clutch, auto-open, approach along a hand's approach direction.
//
// Every motion is continuous, not stepped: conservative advancement (distance bounds over motion
// bounds) moves as far as no point can reach another body, so the result is the first contact
// along the path, however thin the parts, and ends with the touching pair closer than half the
// contact threshold but not interpenetrating.
#pragma once

#include <string>
#include <vector>

#include "graspsim/motion/scene.h"

namespace graspsim::motion {

enum class MotionStatus {
  kReached,            ///< the target, with no new contact on the way
  kContact,            ///< stopped at first contact (contacts are in the state)
  kBlocked,            ///< an existing contact prevents the motion: nothing moved
  kStartsInCollision,  ///< the moving bodies interpenetrate something before moving
  kRefused,            ///< the request cannot be carried out (message says why)
  kFailsafe,           ///< gave up after too many steps (message says where)
};

const char* ToString(MotionStatus status);

struct MotionResult {
  MotionStatus status = MotionStatus::kReached;
  double fraction = 1;  ///< of the path travelled (1 when reached)
  std::string message;
  int distance_queries = 0;
  int steps = 0;
  bool moved() const { return fraction > 0; }
};

struct MotionOptions {
  /// Distance bounds may be this much (relatively) below the truth: larger prunes more of the
  /// hierarchies per query but takes more, shorter steps.
  double relative_error = 1.0;
  int max_steps = 20000;
  int friction_edges = 8;
};

/// Moves robot r's base from its pose toward X_WTarget (translation linear, rotation by slerp)
/// and stops at the first contact; everything mounted on it follows. A robot mounted on another
/// moves through its parent's inverse kinematics (multibody/platform_kinematics.h, the parent
/// alone): the path is solved at waypoints 5 mm / 5° apart and the parent's DOFs move straight
/// between them with MoveDofsToContact's stop rules; a target (or a waypoint) out of the
/// parent's reach is kRefused, before anything moves when it is the target.
MotionResult MoveRobotTo(const Scene& scene, SceneState* state, int robot,
                         const math::RigidTransform& X_WTarget, const MotionOptions& options = {});

/// Moves world body b toward X_WTarget and stops at the first contact.
MotionResult MoveBodyTo(const Scene& scene, SceneState* state, int body,
                        const math::RigidTransform& X_WTarget, const MotionOptions& options = {});

/// Moves hand r up to `distance` (m) along its approach direction; kContact when it touched.
MotionResult ApproachToContact(const Scene& scene, SceneState* state, int robot, double distance,
                               const MotionOptions& options = {});

/// Drives robot r's DOFs toward `targets` (clamped to each DOF's range), DOF i at speed
/// |rates[i]| (a rate of 0 freezes it; speeds only set how the DOFs keep pace with each other),
/// each joint stopping when a contact of its chain prevents the motion (reference §6.2): a rigid
/// DOF stops when any of its joints does, a breakaway DOF lets its other joints go on (the
/// Barrett's clutch), a compliant one stops joint by joint.
MotionResult MoveDofsToContact(const Scene& scene, SceneState* state, int robot,
                               const std::vector<double>& targets, const std::vector<double>& rates,
                               const MotionOptions& options = {});

/// Auto-grasp (reference §6.3, static mode): each DOF closes toward its max (its min when its
/// default velocity × speed_factor is negative) at that speed; DOFs with default velocity 0 stay.
/// A negative speed factor opens the hand (auto-open).
MotionResult AutoGrasp(const Scene& scene, SceneState* state, int robot, double speed_factor = 1,
                       const MotionOptions& options = {});

/// Opens hand r the way auto-grasp closes it (speed factor −1).
MotionResult AutoOpen(const Scene& scene, SceneState* state, int robot,
                      const MotionOptions& options = {});

}  // namespace graspsim::motion
