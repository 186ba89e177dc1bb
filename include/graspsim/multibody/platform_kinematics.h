// Robots mounted on robots (the paper's platforms, e.g. Obelix: a Barrett on a PUMA 560 on an
// XR4000 base): a mounted robot's base is where its parent's chain end puts it, so moving that
// base means solving the parent's inverse kinematics — and, when the parent alone cannot reach,
// the kinematics of the robots that carry the parent too. Pure kinematics: no collision here
// (motion/reachability.h adds the obstacles).
#pragma once

#include <string>
#include <vector>

#include "graspsim/math/rigid_transform.h"
#include "graspsim/multibody/inverse_kinematics.h"
#include "graspsim/multibody/world.h"

namespace graspsim::multibody {

/// A robot that carries another on the end of one of its chains.
struct Carrier {
  int robot = 0;
  int chain = 0;
  /// From the chain end to the base of the robot it carries (RobotConnection::X_EndChild).
  math::RigidTransform X_EndChild = math::RigidTransform::Identity();
};

/// How far a carrier's chain can put the base it carries from the chain's own base: Σ |a| + |d|
/// over its joints (a prismatic joint's offset counted, not its stroke) plus |X_EndChild|. A
/// length scale, not a bound on the reachable set.
double CalcCarrierReach(const WorldModel& model, const Carrier& carrier);

/// The robots that carry robot r, its parent first and the root last; empty for a root robot.
/// Throws InputError for a robot index out of range or a world that does not hold together.
std::vector<Carrier> CalcCarriers(const WorldModel& model, int robot);

struct PlatformIkOptions {
  IkOptions ik;
  /// How many carriers may move, counted from the parent up: 1 moves the parent's chain only
  /// (GraspIt!'s rule, Robot::setTran); more let the robots that carry the parent move too when
  /// the parent alone cannot reach. Values above the tree's depth mean every carrier.
  int levels = 1;
  /// Match the base origin only; the rotation of the target is ignored.
  bool position_only = false;
};

/// DOF values of one carrier.
struct CarrierDofs {
  int robot = 0;
  std::vector<double> dof_values;  ///< every DOF of the robot
};

struct PlatformIkResult {
  bool converged = false;  ///< the base reaches the target within the tolerances and DOF limits
  /// The carriers' DOF values, parent first (only those that were allowed to move); on failure
  /// the closest configuration found.
  std::vector<CarrierDofs> carriers;
  int levels_used = 0;           ///< how many carriers the solution moves (0 for a root robot)
  double position_error = 0;     ///< m, base origin to target
  double orientation_error = 0;  ///< rad
  int iterations = 0;            ///< of the iterative solvers, summed
  std::string solver;            ///< "PUMA 560 closed form", "damped least squares", ...
  std::string reason;            ///< why not converged; empty when converged
};

/// DOF values of robot r's carriers (up to `options.levels` of them) that put r's base at
/// X_WBase, from the state's configuration: first the parent's chain alone (SolveIk: an analytic
/// solver of the parent's type if registered), then, when that fails and levels allow, the
/// parent and its carriers together (damped least squares over all their DOFs, restarts
/// included). For a root robot nothing needs solving (converged, no carriers). Never throws for
/// an unreachable target; throws InputError for a bad robot index, a non-finite target or a
/// state that does not fit the model.
PlatformIkResult SolvePlatformIk(const WorldModel& model, const WorldState& state, int robot,
                                 const math::RigidTransform& X_WBase,
                                 const PlatformIkOptions& options = {});

struct BaseMoveResult {
  bool moved = false;
  std::string reason;           ///< why the move was refused; empty when moved
  PlatformIkResult ik;          ///< for a mounted robot
  double attachment_error = 0;  ///< m: |base origin − target| after the move (FK, not the IK)
  double attachment_orientation_error = 0;  ///< rad
};

/// Puts robot r's base at X_WBase. A root robot's pose is set. For a mounted robot the carriers'
/// DOFs are solved (SolvePlatformIk) and, when a solution exists, written to the state: the
/// parent chain moves to keep the attachment and every robot below follows (CalcWorldPoses).
/// When no solution exists the move is refused with the reason and the state is left exactly as
/// it was.
BaseMoveResult SetRobotBasePose(const WorldModel& model, WorldState* state, int robot,
                                const math::RigidTransform& X_WBase,
                                const PlatformIkOptions& options = {});

}  // namespace graspsim::multibody
