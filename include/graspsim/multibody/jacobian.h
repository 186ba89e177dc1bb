// Jacobians of robot link points in the world frame: how a point fixed on a link moves, and how
// the link turns, for joint rates (per chain, DH joints of §1.5) and for DOF rates (through the
// linear DOF → joint coupling of §1.4). Grasp analysis builds the hand Jacobian from these.
#pragma once

#include <Eigen/Core>

#include "graspsim/math/rigid_transform.h"
#include "graspsim/multibody/robot.h"

namespace graspsim::multibody {

/// 6 × n: rows 0–2 the angular velocity of the link, rows 3–5 the velocity of the point, world
/// frame, per unit rate of each column's coordinate.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;
/// 3 × n: the velocity of a point only.
using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// Jacobian of the point p_W (world frame, taken as fixed on `link`) in the joint rates of the
/// link's own chain: one column per joint of the chain (joints after the link's last joint, and
/// every joint for the palm, have zero columns). A revolute joint turns about the z axis of its
/// proximal DH frame, a prismatic one slides along it (Rz(θ)·Tz(d)·Tx(a)·Rx(α)). `poses` must be
/// those of `state` (CalcRobotPoses); the palm is treated as fixed. Throws InputError for a link
/// that does not exist.
Jacobian CalcChainJacobian(const RobotModel& model, const RobotState& state,
                           const RobotPoses& poses, const LinkRef& link, const math::Vector3& p_W);

/// The same point in DOF rates: one column per DOF, column d = Σ over the DOF's coupled joints in
/// the link's chain of static_ratio × the joint's column. A joint whose breakaway clutch has
/// slipped (RobotState::breakaway) is held at its break value and contributes nothing, as
/// CalcJointValues has it.
Jacobian CalcDofJacobian(const RobotModel& model, const RobotState& state, const RobotPoses& poses,
                         const LinkRef& link, const math::Vector3& p_W);

/// d q_joint / d DOF value for every joint (rows in chain order, chain 0 joint 0 first) and DOF
/// (columns): the coupling matrix, with zero rows for joints without a DOF or broken away.
Eigen::MatrixXd CalcCouplingMatrix(const RobotModel& model, const RobotState& state);

/// Rows 3–5 of CalcDofJacobian: the point's velocity only.
PointJacobian CalcDofPointJacobian(const RobotModel& model, const RobotState& state,
                                   const RobotPoses& poses, const LinkRef& link,
                                   const math::Vector3& p_W);

}  // namespace graspsim::multibody
