// What a robot is (RobotModel, immutable after loading) and where it is (RobotState), with forward
// kinematics that takes both (architecture §3.1).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graspsim/math/rigid_transform.h"
#include "graspsim/multibody/body.h"
#include "graspsim/multibody/joint.h"

namespace graspsim::multibody {

/// r: joints move rigidly with the DOF; b: Barrett breakaway clutch; c: compliant (springs).
enum class DofType { kRigid, kBreakaway, kCompliant };

/// A joint of a robot, by chain and index within the chain.
struct JointRef {
  int chain = 0;
  int joint = 0;
  bool operator==(const JointRef& o) const { return chain == o.chain && joint == o.joint; }
};

struct DofModel {
  DofType type = DofType::kRigid;
  double default_velocity = 0;  ///< signed auto-grasp speed (rad/s or m/s); 0: does not close
  double max_effort = 0;        ///< N·m (revolute) or N (prismatic)
  double kp = 0;                ///< N·m/rad or N/m
  double kd = 0;                ///< N·m·s/rad or N·s/m
  double dragger_scale = 0;     ///< GUI only, as in the file
  double default_value = 0;     ///< rad or m, inside [min_value, max_value]
  double breakaway_torque = 0;  ///< N·m (type b only)
  double min_value = 0;         ///< intersection over coupled joints of their limits / ratio
  double max_value = 0;
  bool prismatic = false;        ///< drives prismatic joints (units m) rather than revolute (rad)
  std::vector<JointRef> joints;  ///< coupled joints, in robot-wide joint order
  std::vector<double> static_ratios;  ///< per coupled joint: q_joint = static_ratio · DOF value
};

enum class DynamicJointType { kRevolute, kPrismatic, kUniversal, kBall };

struct LinkModel {
  BodyModel body;  ///< name <robot>_chain<c>_link<l>
  DynamicJointType dynamic_joint = DynamicJointType::kRevolute;
  int last_joint = 0;           ///< index in the chain of the last joint before this link
  bool collisions_off = false;  ///< collisionRule="Off"
};

struct ChainModel {
  math::RigidTransform X_PalmBase = math::RigidTransform::Identity();  ///< palm → joint 0 frame
  std::vector<JointModel> joints;
  std::vector<LinkModel> links;
};

/// A body of a robot: chain −1 is the palm (base link).
struct LinkRef {
  int chain = -1;
  int link = 0;
  bool operator==(const LinkRef& o) const { return chain == o.chain && link == o.link; }
};

struct DisabledCollision {
  LinkRef first;
  LinkRef second;
};

/// Approach direction of a hand, in the palm frame (reference §1.2).
struct Approach {
  math::Vector3 p_PalmRef_Palm = math::Vector3::Zero();   ///< reference location (m)
  math::Vector3 direction_Palm = math::Vector3::UnitZ();  ///< unit
};

struct RobotModel {
  std::string name;        ///< file-name stem up to the first dot
  std::string class_name;  ///< the file's `type`: Robot, Hand, Barrett, Puma560, ...
  std::string db_name;
  BodyModel palm;  ///< base link, named <robot>Base
  std::vector<DofModel> dofs;
  std::vector<ChainModel> chains;
  std::vector<DisabledCollision>
      disabled_collisions;  ///< from the file (disableCollision, collisionRule)
  Approach approach;        ///< identity approach (palm +z) when the file has none
  bool has_approach = false;
  std::string eigen_grasps_file;  ///< absolute paths, empty when absent
  std::string virtual_contacts_file;
  std::string cyber_glove_file;
  std::string source_file;  ///< absolute path of the robot file

  /// GraspIt!'s `Robot` class and its arm `Puma560` cannot grasp; Hand and its subclasses can.
  bool is_hand() const { return class_name != "Robot" && class_name != "Puma560"; }
  int joint_count() const;
  int link_count() const;  ///< chain links, palm excluded
  /// Approach frame in the palm frame: z = direction, x = palm X unless |z·X| > 0.9 then Y.
  math::RigidTransform CalcApproachFrame() const;
};

/// Per coupled joint of a breakaway DOF (same order as DofModel::joints): the value the joint
/// was left at when the clutch broke away, or none while it follows the coupling.
using BreakawayState = std::vector<std::optional<double>>;

/// Where a robot is: its DOF values. Base poses live in the world state.
struct RobotState {
  std::vector<double> dof_values;         ///< rad or m, one per DOF
  std::vector<BreakawayState> breakaway;  ///< one per DOF (empty for non-breakaway DOFs)
};

/// DOF values at their defaults, no breakaway.
RobotState MakeDefaultState(const RobotModel& model);

/// Joint values q[chain][joint] for a state: ratio × DOF value, a broken-away joint at its break
/// value, a joint with no DOF at 0.
std::vector<std::vector<double>> CalcJointValues(const RobotModel& model, const RobotState& state);

/// Throws InputError if the state does not fit the model (sizes) or a DOF value is not finite.
void ValidateState(const RobotModel& model, const RobotState& state);

/// World poses of every body of one robot.
struct RobotPoses {
  math::RigidTransform X_WPalm = math::RigidTransform::Identity();
  std::vector<std::vector<math::RigidTransform>> X_WLink;  ///< [chain][link]
};

/// Forward kinematics: link l of chain c is at X_WPalm · X_PalmBase · DH_0(q_0) ··· DH_k(q_k) with
/// k = links[l].last_joint.
void CalcRobotPoses(const RobotModel& model, const RobotState& state,
                    const math::RigidTransform& X_WPalm, RobotPoses* poses);

/// Pose of the end of chain c (frame after its last link's last joint): where children mount.
math::RigidTransform CalcChainEndPose(const RobotModel& model, const RobotPoses& poses, int chain);

}  // namespace graspsim::multibody
