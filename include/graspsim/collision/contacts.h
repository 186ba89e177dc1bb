// Contact determination (reference §5.2–5.4, the paper's contact regions): for two bodies closer
// than the contact threshold but not interpenetrating, the points where they touch, each with a
// normal, a contact frame, friction coefficients and its friction-cone edges.
#pragma once

#include <vector>

#include "graspsim/collision/collision_model.h"
#include "graspsim/math/rigid_transform.h"
#include "graspsim/multibody/material.h"

namespace graspsim::collision {

/// Where two placed meshes touch, seen from mesh A: one point per contact of the region.
struct ContactGeometry {
  math::Vector3 p_WA = math::Vector3::Zero();       ///< point on A's surface, world frame
  math::Vector3 p_WB = math::Vector3::Zero();       ///< matching point on B's surface
  math::Vector3 nhat_A_W = math::Vector3::UnitZ();  ///< unit, into A: the direction B pushes A
  double distance = 0;                              ///< |p_WA − p_WB| (m)
};

/// The contact region of two placed meshes closer than `threshold` (m), as the paper builds it:
/// every triangle pair within the threshold gives its closest features (vertex/edge pairs one
/// point; a pair with a face the other triangle clipped on the face plane, the points nearest the
/// plane); duplicates merge; an edge or vertex contact that the triangles sharing that edge or
/// vertex do not also find is dropped (the paper's Fig. 7); contacts are grouped by normal and
/// each group is reduced to its perimeter (two end points of a colinear group, the vertices of a
/// planar group's convex hull). Empty when the meshes are farther apart or interpenetrate.
std::vector<ContactGeometry> CalcContactRegion(const CollisionGeometry& a,
                                               const math::RigidTransform& X_WA,
                                               const CollisionGeometry& b,
                                               const math::RigidTransform& X_WB, double threshold);

/// A contact on its owner body (reference §5.3); its mate on the other body mirrors it.
struct Contact {
  int body = -1;   ///< owner, a collision-body index of the CollisionModel
  int other = -1;  ///< the body touching it
  math::Vector3 p_W = math::Vector3::Zero();        ///< on the owner's surface
  math::Vector3 p_other_W = math::Vector3::Zero();  ///< the matching point on the other body
  math::Vector3 nhat_W = math::Vector3::UnitZ();    ///< unit, into the owner
  double distance = 0;                              ///< m
  /// Contact frame in the world: origin p_W, z = nhat, x = normalize(nhat × X_B) with X_B the
  /// owner's body x axis (its z axis when nhat ∥ X_B), y = z × x — so the frame turns with the
  /// owner, as GraspIt!'s does.
  math::RigidTransform X_WC = math::RigidTransform::Identity();
  double mu_static = 0;  ///< from the two bodies' materials; grasp analysis uses this one
  double mu_kinetic = 0;
  /// Edges of the linearised friction cone for a unit normal force, world frame:
  /// nhat + µs (cos θk x + sin θk y), θk = 2πk/m (reference §5.4; m = 8 by default).
  std::vector<math::Vector3> friction_edges_W;
};

struct ContactOptions {
  double threshold = 1e-4;  ///< m: bodies closer than this touch (GraspIt!'s 0.1 mm)
  int friction_edges = 8;
};

/// Contacts between collision bodies `owner` and `other` placed at `X_WBody`, owned by `owner`;
/// friction from `materials` and each body's material (CollisionModel::material).
std::vector<Contact> FindContacts(const CollisionModel& model, int owner, int other,
                                  const std::vector<math::RigidTransform>& X_WBody,
                                  const multibody::MaterialTable& materials,
                                  const ContactOptions& options = {});

/// The same contact seen from the other body: points swapped, normal reversed, frame on it.
Contact MateOf(const Contact& contact, const math::RigidTransform& X_WOther);

/// The contact frame of §5.3 for a normal (into the owner) at a point, given the owner's pose.
math::RigidTransform CalcContactFrame(const math::Vector3& p_W, const math::Vector3& nhat_W,
                                      const math::RigidTransform& X_WOwner);

}  // namespace graspsim::collision
