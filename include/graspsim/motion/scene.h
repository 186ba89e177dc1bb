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

  /// Farthest point of collision body b's mesh from its own frame origin (m).
  double mesh_radius(int body) const { return mesh_radius_.at(body); }
  /// Bound on the distance of any point of link l (chain c of robot r) from the axis of joint j
  /// of that chain (j ≤ the link's last joint), whatever the joint values: the lever arm that
  /// turns a joint rate into a point speed.
  double lever_bound(int robot, int chain, int joint, int link) const {
    return lever_.at(robot).at(chain).at(link).at(joint);
  }

 private:
  multibody::World world_;
  collision::CollisionModel collision_;
  std::vector<int> world_body_;
  std::vector<int> palm_body_;
  std::vector<std::vector<std::vector<int>>> link_body_;
  std::vector<std::vector<int>> carried_;
  std::vector<std::vector<bool>> carries_;
  std::vector<double> mesh_radius_;
  std::vector<std::vector<std::vector<std::vector<double>>>> lever_;  // [robot][chain][link][joint]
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
