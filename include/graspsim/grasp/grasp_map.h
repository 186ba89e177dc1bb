// The grasp map and the hand Jacobian of a grasp (Murray, Li & Sastry 1994, ch. 5; Prattichizzo &
// Trinkle, Springer Handbook of Robotics, ch. "Grasping"): k point contacts with friction between
// the links of one hand and one object. Contact i has the object-side contact frame C_i of §5.3
// (origin on the object's surface, z = the normal into the object), and its contact force f_i
// (what the finger pushes on the object, N) is a 3-vector in C_i.
//
//   G   (6 × 3k): object wrench [force; torque about the object's centre of mass], world frame,
//                 from the stacked contact forces f = [f_1; …; f_k]:  w = G f.
//   J_h (3k × n): velocities of the finger-link points at the contacts, each in its contact frame,
//                 from the n DOF rates (multibody::CalcDofJacobian).
//
// By duality τ = J_hᵀ f are the DOF torques (N·m, or N for prismatic DOFs) that hold the contact
// forces, and Gᵀ ν = [R_iᵀ (v − r_i × ω)] gives the object-side contact velocities for an object
// twist ν = [v of the centre of mass; ω]. A palm contact has zero rows in J_h: the palm is fixed.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "graspsim/collision/contacts.h"
#include "graspsim/math/rigid_transform.h"
#include "graspsim/multibody/robot.h"

namespace graspsim::grasp {

/// A contact owned by the object (normal into it, frame X_WC on it) and the hand link touching it.
struct HandContact {
  collision::Contact contact;
  multibody::LinkRef link;
};

struct GraspKinematics {
  Eigen::MatrixXd G;                ///< 6 × 3k
  Eigen::MatrixXd J_h;              ///< 3k × DOF count
  std::vector<double> mu;           ///< per contact, static friction
  std::vector<math::Matrix3> R_WC;  ///< per contact frame, columns x, y, z (normal) in world
  std::vector<math::Vector3> p_W;   ///< contact points
  math::Vector3 p_WCom = math::Vector3::Zero();
  int contact_count() const { return static_cast<int>(mu.size()); }
};

/// G and J_h for `contacts` on an object whose centre of mass is at p_WCom, the hand at `state`
/// with `poses` (CalcRobotPoses of that state). Throws InputError for a link the model lacks or a
/// contact whose normal is not unit length.
GraspKinematics CalcGraspKinematics(const std::vector<HandContact>& contacts,
                                    const multibody::RobotModel& hand,
                                    const multibody::RobotState& state,
                                    const multibody::RobotPoses& poses,
                                    const math::Vector3& p_WCom);

}  // namespace graspsim::grasp
