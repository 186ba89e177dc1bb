// The stages of a contact region before reduction, exposed for tests: the raw contacts of every
// triangle pair and the paper's Fig. 7 test that drops the spurious ones.
#pragma once

#include <vector>

#include "collision/internal_collision_geometry.h"
#include "collision/internal_contact_features.h"

namespace graspsim::collision::internal {

/// Points of a triangle pair within this fraction of the threshold of the pair's minimum
/// distance are all closest points: a face lying on a face, tilted by at most this much over
/// the threshold, still touches along its whole overlap.
inline constexpr double kFlatFraction = 0.01;
/// A neighbouring triangle nearer than the contact by more than this (m) shows that the contact
/// is not a local minimum of the distance between the surfaces.
inline constexpr double kLocalMinimumTolerance = 1e-9;

/// Every triangle pair's closest features within `threshold`, in A's body frame, before the
/// Fig. 7 test and any merging. False (and `raw` empty) when the meshes interpenetrate.
bool CalcRawContacts(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                     const CollisionGeometry& b, const math::RigidTransform& X_WB, double threshold,
                     std::vector<RawContact>* raw);

/// The paper's Fig. 7 test: a contact on an edge or vertex of its triangle is real only if no
/// other triangle sharing that edge or vertex comes nearer to the contact's point on the other
/// body, on either side — i.e. the point pair is a local minimum of the distance between the two
/// surfaces. A triangle pair in isolation can have its closest points on an edge that a
/// neighbouring face hides, and their direction is then no direction the bodies can push.
/// `X_AB` places B's mesh in A's frame, where `contact` is.
bool IsLocalDistanceMinimum(const RawContact& contact, const CollisionGeometry& a,
                            const CollisionGeometry& b, const math::RigidTransform& X_AB);

}  // namespace graspsim::collision::internal
