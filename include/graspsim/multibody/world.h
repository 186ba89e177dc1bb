// A world: bodies and robots (models, shared and immutable), how robots are mounted on each other,
// and the state that says where everything is.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "graspsim/math/rigid_transform.h"
#include "graspsim/multibody/body.h"
#include "graspsim/multibody/material.h"
#include "graspsim/multibody/robot.h"

namespace graspsim::multibody {

enum class BodyRole { kObstacle, kGraspable };

struct WorldBody {
  std::shared_ptr<const BodyModel> model;
  BodyRole role = BodyRole::kObstacle;
  std::string filename;  ///< as the world file names it (relative to the models root); may be empty
};

struct WorldRobot {
  std::shared_ptr<const RobotModel> model;
  std::string filename;  ///< as the world file names it
};

/// Robot `child` mounted on the end of chain `parent_chain` of robot `parent`:
/// X_W(child base) = X_W(parent chain end) · X_EndChild. The optional mount piece sits at the
/// child base pose.
struct RobotConnection {
  int parent_robot = 0;
  int parent_chain = 0;
  int child_robot = 0;
  math::RigidTransform X_EndChild = math::RigidTransform::Identity();
  std::shared_ptr<const BodyModel> mount;  ///< named <child robot>_mount; may be null
  std::string mount_filename;
};

/// Inventor camera: position, orientation, focal distance (metres).
struct Camera {
  math::Vector3 p_WCamera = math::Vector3::Zero();
  math::Quaternion R_WCamera = math::Quaternion::Identity();
  double focal_distance = 1;
};

struct WorldModel {
  std::vector<WorldBody> bodies;
  std::vector<WorldRobot> robots;
  std::vector<RobotConnection> connections;
  std::optional<Camera> camera;
  MaterialTable materials = MaterialTable::GraspItDefaults();
  double contact_threshold = 1e-4;  ///< m: 0.1 mm, the paper's value

  /// The connection whose child is robot r, or null for a root robot.
  const RobotConnection* FindParentConnection(int robot) const;
};

struct WorldState {
  std::vector<math::RigidTransform> X_WBody;   ///< one per body
  std::vector<math::RigidTransform> X_WRobot;  ///< palm pose of each robot; for a mounted robot
                                               ///< it is derived (CalcWorldPoses) and kept in sync
  std::vector<RobotState> robots;
};

struct World {
  WorldModel model;
  WorldState state;
};

struct WorldPoses {
  std::vector<math::RigidTransform> X_WBody;
  std::vector<RobotPoses> robots;
  std::vector<math::RigidTransform> X_WMount;  ///< one per connection (identity when no mount)
};

/// Poses of everything: roots at their state pose, children following their parents' chain ends.
/// Throws InputError on a connection cycle or a bad index.
WorldPoses CalcWorldPoses(const WorldModel& model, const WorldState& state);

/// Copies every robot's palm pose from `poses` (CalcWorldPoses of `state`) into
/// state->X_WRobot, which is how a mounted robot's entry is kept in step with its parent.
void StorePalmPoses(const WorldPoses& poses, WorldState* state);

/// Throws InputError if the state's sizes do not match the model or indices are out of range.
void ValidateWorld(const World& world);

}  // namespace graspsim::multibody
