// Reachability (the paper's use of the Obelix platform in the living room): can the robots that
// carry a hand put it at a given pose without any of them running into the room? Inverse
// kinematics of the platform (multibody/platform_kinematics.h) proposes configurations; the
// collision model disposes.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "graspsim/math/rigid_transform.h"
#include "graspsim/motion/scene.h"
#include "graspsim/multibody/platform_kinematics.h"

namespace graspsim::motion {

struct ReachOptions {
  /// Tolerances and how many carriers may move (default: all of them). The IK's own restarts
  /// apply to each configuration tried.
  multibody::PlatformIkOptions ik = [] {
    multibody::PlatformIkOptions options;
    options.levels = 1 << 20;
    options.ik.restarts = 0;
    return options;
  }();
  /// Configurations tried: the first from the state's own DOF values, the others from seeded
  /// random DOF values of the carriers (which also picks other branches of an analytic solver).
  int configurations = 64;
  unsigned seed = 20261214;
};

struct ReachResult {
  bool reachable = false;
  std::string reason;  ///< why not; empty when reachable
  /// The carriers' DOF values that reach the pose without collision, parent first (empty for a
  /// root robot); when not reachable, those of the closest configuration found.
  std::vector<multibody::CarrierDofs> carriers;
  int levels_used = 0;
  double position_error = 0;     ///< m, of the configuration reported
  double orientation_error = 0;  ///< rad
  int configurations_tried = 0;
  int configurations_reaching = 0;  ///< of those tried, how many reach the pose (IK converged)
  /// Colliding pairs (collision body names) of the first configuration that reached the pose but
  /// collided, or of the hand itself at the pose.
  std::vector<std::pair<std::string, std::string>> collisions;
  /// The world state with the solution applied (a copy of the input when not reachable).
  multibody::WorldState state;
};

/// Whether robot r's base can be at X_WBase with every moved body — the robot, everything it
/// carries and every carrier that moves — free of interpenetration with the rest of the scene
/// and with each other (pairs the collision filter allows). A root robot is placed directly and
/// only checked. Never throws for an unreachable or colliding pose; throws InputError for a bad
/// robot index, a non-finite pose or a state that does not fit the scene.
ReachResult CalcReach(const Scene& scene, const multibody::WorldState& state, int robot,
                      const math::RigidTransform& X_WBase, const ReachOptions& options = {});

}  // namespace graspsim::motion
