// A world ready for motion: its model with collision geometry and the bounds that conservative
// advancement needs (built once, immutable, shared by threads), and the state one thread moves.
#pragma once

#include <memory>
#include <vector>

#include "graspsim/collision/collision_model.h"
#include "graspsim/collision/contacts.h"
#include "graspsim/multibody/world.h"

namespace graspsim::motion {

class Scene {
 public:
  /// Throws InputError if the world does not hold together (ValidateWorld) or names unknown
  /// materials.
  explicit Scene(multibody::World world);

  const multibody::WorldModel& world() const { return world_.model; }
  /// The state the world was loaded in.
  const multibody::WorldState& initial_state() const { return world_.state; }
  const collision::CollisionModel& collision() const { return collision_; }
  double contact_threshold() const { return world_.model.contact_threshold; }

  /// Collision body of a world body, a robot's palm or one of its links (−1 when none).
  int world_body(int body) const;
  int palm_body(int robot) const { return palm_body_.at(robot); }
  int link_body(int robot, int chain, int link) const {
    return link_body_.at(robot).at(chain).at(link);
  }
  /// Collision bodies carried along when robot r's base moves: its own, those of every robot
  /// mounted below it, and their mount pieces.
  const std::vector<int>& carried_bodies(int robot) const { return carried_.at(robot); }
  /// Whether collision body b is carried by robot r's base.
  bool carries(int robot, int body) const { return carries_.at(robot).at(body); }

  /// What collision body b is: a world body, a robot's palm or link, or a mount piece.
  const multibody::BodyModel& body_model(int body) const { return *body_model_.at(body); }
  /// Farthest point of collision body b's mesh from its own frame origin (m).
  double mesh_radius(int body) const { return mesh_radius_.at(body); }
  /// How joint j of chain c (j ≤ the link's last joint) moves the points of link l of robot r,
  /// whatever the joint values, as a rotation term of a point-speed bound (in the link frame,
  /// rate 0): about the last joint's own axis exactly, about an earlier joint through the
  /// distance to the last joint's frame origin plus the DH lengths between (prismatic joints
  /// translate: `prismatic`).
  struct JointMotion {
    collision::PointSpeedBound::Rotation rotation;
    bool prismatic = false;
  };
  const std::vector<JointMotion>& joint_motions(int robot, int chain, int link) const {
    return joint_motions_.at(robot).at(chain).at(link);
  }

 private:
  multibody::World world_;
  collision::CollisionModel collision_;
  std::vector<int> world_body_;
  std::vector<int> palm_body_;
  std::vector<std::vector<std::vector<int>>> link_body_;
  std::vector<std::vector<int>> carried_;
  std::vector<std::vector<bool>> carries_;
  std::vector<const multibody::BodyModel*> body_model_;  // held by world_'s shared models
  std::vector<double> mesh_radius_;
  std::vector<std::vector<std::vector<std::vector<JointMotion>>>> joint_motions_;  // [r][c][l][j]
};

/// Where everything of a scene is, and what touches what: one per thread.
struct SceneState {
  multibody::WorldState world;
  multibody::WorldPoses poses;
  std::vector<math::RigidTransform> X_WBody;  ///< per collision body
  /// Every contact, both sides of each touching pair (a contact and its mate).
  std::vector<collision::Contact> contacts;
};

/// A state at `world` (poses computed, contacts found).
SceneState MakeSceneState(const Scene& scene, multibody::WorldState world);
/// Recomputes poses after `state->world` changed (contacts are left as they were).
void UpdatePoses(const Scene& scene, SceneState* state);
/// Recollects the contacts of every pair closer than the threshold.
void FindAllContacts(const Scene& scene, SceneState* state);
/// Pairs of collision bodies that interpenetrate.
std::vector<std::pair<int, int>> FindCollisions(const Scene& scene, const SceneState& state);

/// Contacts owned by collision body b.
std::vector<const collision::Contact*> ContactsOn(const SceneState& state, int body);

}  // namespace graspsim::motion
