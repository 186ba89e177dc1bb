// A two-finger pinch for the grasp-force and manipulability tests: two prismatic fingers on the
// world x axis close on the side faces x = ±half_width of a box centred at the origin (its centre
// of mass). Finger 0 comes from −x, finger 1 from +x; one DOF drives both (a parallel gripper)
// or each has its own.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "graspsim/collision/contacts.h"
#include "graspsim/grasp/grasp_map.h"
#include "graspsim/multibody/robot.h"

namespace graspsim::grasp::testing {

struct Pinch {
  multibody::RobotModel hand;
  multibody::RobotState state;
  multibody::RobotPoses poses;
  std::vector<HandContact> contacts;
  GraspKinematics kinematics;
};

inline Pinch MakePinch(double half_width, double mu, bool coupled, double max_effort = 0) {
  using multibody::JointModel;
  Pinch p;
  p.hand.name = "pinch";
  p.hand.class_name = "Hand";
  for (int c = 0; c < 2; ++c) {
    multibody::ChainModel chain;
    // The prismatic joint slides along its proximal z axis: turn z onto ±x, start 0.1 m out.
    const double sign = c == 0 ? 1 : -1;
    chain.X_PalmBase = math::MakeRigidTransform(
        math::Quaternion(Eigen::AngleAxisd(sign * M_PI / 2, math::Vector3::UnitY())),
        math::Vector3(-sign * 0.1, 0, 0));
    JointModel joint;
    joint.type = multibody::JointType::kPrismatic;
    joint.dof = coupled ? 0 : c;
    joint.max_value = 0.1;
    chain.joints = {joint};
    chain.links.resize(1);
    p.hand.chains.push_back(chain);
  }
  for (int d = 0; d < (coupled ? 1 : 2); ++d) {
    multibody::DofModel dof;
    dof.prismatic = true;
    dof.max_value = 0.1;
    dof.max_effort = max_effort;
    if (coupled) {
      dof.joints = {{0, 0}, {1, 0}};
      dof.static_ratios = {1, 1};
    } else {
      dof.joints = {{d, 0}};
      dof.static_ratios = {1};
    }
    p.hand.dofs.push_back(dof);
  }
  p.state = multibody::MakeDefaultState(p.hand);
  for (double& q : p.state.dof_values) q = 0.1 - half_width;  // fingertips on the faces
  multibody::CalcRobotPoses(p.hand, p.state, math::RigidTransform::Identity(), &p.poses);
  for (int c = 0; c < 2; ++c) {
    const double sign = c == 0 ? 1 : -1;
    collision::Contact contact;
    contact.p_W = math::Vector3(-sign * half_width, 0, 0);
    contact.p_other_W = contact.p_W;
    contact.nhat_W = math::Vector3(sign, 0, 0);  // into the box
    contact.X_WC =
        collision::CalcContactFrame(contact.p_W, contact.nhat_W, math::RigidTransform::Identity());
    contact.mu_static = mu;
    p.contacts.push_back({contact, {c, 0}});
  }
  p.kinematics = CalcGraspKinematics(p.contacts, p.hand, p.state, p.poses, math::Vector3::Zero());
  return p;
}

}  // namespace graspsim::grasp::testing
