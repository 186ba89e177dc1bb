// Closed-form inverse kinematics of a PUMA 560 type arm (reference §11.6): six revolute joints,
// the first three placing the wrist centre, the last three a spherical wrist. Worked out from the
// model's own DH parameters, so the shoulder offset (d of joints 1 and 2), the forearm offset (a
// of joint 2), the forearm length (d of joint 3), the base height (d of joint 0) and a tool
// offset in joint 5 (d, a, α) are taken as the file gives them.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "graspsim/math/rigid_transform.h"
#include "graspsim/multibody/inverse_kinematics.h"
#include "graspsim/multibody/robot.h"

namespace graspsim::multibody {

/// One of the eight solutions: shoulder (θ0) right or left, elbow (θ2) up or down, wrist (θ4)
/// flipped or not. Joint values exclude the joints' DH offsets (JointModel::CalcTransform).
struct Puma560Solution {
  bool shoulder_left = false;
  bool elbow_up = false;
  bool wrist_flipped = false;
  std::array<double, 6> joint_values{};  ///< rad, each wrapped by 2π into its limits when possible
  bool within_limits = false;            ///< every joint and DOF inside its limits
};

/// The eight solutions for the pose X_0End of the chain end (CalcChainEndPose) in the frame of
/// the chain's joint 0 (palm · X_PalmBase), or none when the wrist centre is out of reach (the
/// shoulder offset or the arm lengths cannot meet it). Each joint value is wrapped by 2π to the
/// one within its limits nearest `reference` (joint values, e.g. the current ones); at a wrist
/// singularity (θ4 = 0) joint 3 keeps its reference value and joint 5 takes up the rest. Throws
/// InputError when the chain does not have the PUMA's structure (CheckPuma560Structure).
std::optional<std::array<Puma560Solution, 8>> CalcPuma560Solutions(
    const RobotModel& model, const math::RigidTransform& X_0End,
    const std::array<double, 6>& reference);

/// Empty when chain 0 of the model has the structure the closed form assumes: 6 revolute joints
/// each driven by its own DOF, α = 90°, 0°, −90°, ±90°, ±90° for joints 0–4, no a in joint 0,
/// joints 3 and 4 meeting in a point (a = 0 in joint 3, d = a = 0 in joint 4), a in joint 1 and
/// the forearm (a, d of joints 2–3) not zero. Otherwise what does not fit.
std::string CheckPuma560Structure(const RobotModel& model);

/// The analytic solver for a pose target on chain 0: of the solutions within the limits, the one
/// nearest the state's DOF values (Euclidean, in rad). Returns none for a target it does not
/// solve (position only, another chain) so that the caller uses the iterative solver; a pose
/// out of reach or out of the limits gives converged = false with the reason, and the closest
/// configuration of the iterative solver.
std::optional<IkResult> SolvePuma560Ik(const RobotModel& model, const RobotState& state,
                                       const math::RigidTransform& X_WPalm, const IkTarget& target,
                                       const IkOptions& options);

}  // namespace graspsim::multibody
