#include "graspsim/multibody/jacobian.h"

#include <string>

#include "graspsim/common/error.h"

namespace graspsim::multibody {
namespace {

void CheckLink(const RobotModel& model, const LinkRef& link) {
  const bool ok = link.chain == -1
                      ? link.link == 0
                      : link.chain >= 0 && link.chain < static_cast<int>(model.chains.size()) &&
                            link.link >= 0 &&
                            link.link < static_cast<int>(model.chains[link.chain].links.size());
  if (!ok)
    throw InputError(InputLocation{model.source_file, 0, "robot " + model.name},
                     "no link " + std::to_string(link.link) + " in chain " +
                         std::to_string(link.chain) + " for a Jacobian");
}

// Index of chain c's joint 0 in the robot-wide joint order.
int FirstJointIndex(const RobotModel& model, int chain) {
  int index = 0;
  for (int c = 0; c < chain; ++c) index += static_cast<int>(model.chains[c].joints.size());
  return index;
}

}  // namespace

Jacobian CalcChainJacobian(const RobotModel& model, const RobotState& state,
                           const RobotPoses& poses, const LinkRef& link, const math::Vector3& p_W) {
  CheckLink(model, link);
  if (link.chain == -1) return Jacobian::Zero(6, 0);
  const ChainModel& chain = model.chains[link.chain];
  Jacobian J = Jacobian::Zero(6, static_cast<int>(chain.joints.size()));
  const auto q = CalcJointValues(model, state);
  // Walk the chain again from its base: the joints' proximal frames are not kept in the poses.
  math::RigidTransform X_WProximal = poses.X_WPalm * chain.X_PalmBase;
  const int last = chain.links[link.link].last_joint;
  for (int j = 0; j <= last; ++j) {
    const math::Vector3 z = X_WProximal.linear().col(2);
    if (chain.joints[j].type == JointType::kRevolute) {
      J.block<3, 1>(0, j) = z;
      J.block<3, 1>(3, j) = z.cross(p_W - X_WProximal.translation());
    } else {
      J.block<3, 1>(3, j) = z;
    }
    X_WProximal = X_WProximal * chain.joints[j].CalcTransform(q[link.chain][j]);
  }
  return J;
}

Eigen::MatrixXd CalcCouplingMatrix(const RobotModel& model, const RobotState& state) {
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(model.joint_count(), model.dofs.size());
  for (size_t d = 0; d < model.dofs.size(); ++d) {
    const DofModel& dof = model.dofs[d];
    const bool has_breakaway = d < state.breakaway.size() && !state.breakaway[d].empty();
    for (size_t k = 0; k < dof.joints.size(); ++k) {
      if (has_breakaway && state.breakaway[d].at(k)) continue;  // held at its break value
      const JointRef& ref = dof.joints[k];
      C(FirstJointIndex(model, ref.chain) + ref.joint, d) += dof.static_ratios[k];
    }
  }
  return C;
}

Jacobian CalcDofJacobian(const RobotModel& model, const RobotState& state, const RobotPoses& poses,
                         const LinkRef& link, const math::Vector3& p_W) {
  const Jacobian J_chain = CalcChainJacobian(model, state, poses, link, p_W);
  Jacobian J = Jacobian::Zero(6, static_cast<int>(model.dofs.size()));
  if (link.chain == -1) return J;
  const Eigen::MatrixXd C = CalcCouplingMatrix(model, state);
  const int first = FirstJointIndex(model, link.chain);
  J = J_chain * C.middleRows(first, J_chain.cols());
  return J;
}

PointJacobian CalcDofPointJacobian(const RobotModel& model, const RobotState& state,
                                   const RobotPoses& poses, const LinkRef& link,
                                   const math::Vector3& p_W) {
  return CalcDofJacobian(model, state, poses, link, p_W).bottomRows<3>();
}

}  // namespace graspsim::multibody
