#include "graspsim/grasp/grasp_map.h"

#include <cmath>
#include <string>

#include "graspsim/common/error.h"
#include "graspsim/multibody/jacobian.h"

namespace graspsim::grasp {
namespace {

math::Matrix3 Skew(const math::Vector3& v) {
  math::Matrix3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace

GraspKinematics CalcGraspKinematics(const std::vector<HandContact>& contacts,
                                    const multibody::RobotModel& hand,
                                    const multibody::RobotState& state,
                                    const multibody::RobotPoses& poses,
                                    const math::Vector3& p_WCom) {
  const int k = static_cast<int>(contacts.size());
  const int n = static_cast<int>(hand.dofs.size());
  GraspKinematics out;
  out.G = Eigen::MatrixXd::Zero(6, 3 * k);
  out.J_h = Eigen::MatrixXd::Zero(3 * k, n);
  out.p_WCom = p_WCom;
  for (int i = 0; i < k; ++i) {
    const collision::Contact& c = contacts[i].contact;
    if (std::abs(c.nhat_W.norm() - 1) > 1e-6)
      throw InputError("contact " + std::to_string(i) + " has a normal of length " +
                       std::to_string(c.nhat_W.norm()) + ", not a unit vector");
    // The frame's z must be the normal: the frame of the contact found by collision is, but a
    // caller's hand-made contact may not be; re-derive it then so G stays consistent.
    math::Matrix3 R = c.X_WC.linear();
    if ((R.col(2) - c.nhat_W).norm() > 1e-6 || !(R.transpose() * R).isIdentity(1e-6))
      R = collision::CalcContactFrame(c.p_W, c.nhat_W, math::RigidTransform::Identity()).linear();
    const math::Vector3 r = c.p_W - p_WCom;
    out.G.block<3, 3>(0, 3 * i) = R;
    out.G.block<3, 3>(3, 3 * i) = Skew(r) * R;
    const multibody::PointJacobian J =
        multibody::CalcDofPointJacobian(hand, state, poses, contacts[i].link, c.p_W);
    out.J_h.middleRows<3>(3 * i) = R.transpose() * J;
    out.mu.push_back(c.mu_static);
    out.R_WC.push_back(R);
    out.p_W.push_back(c.p_W);
  }
  return out;
}

}  // namespace graspsim::grasp
