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
/// A contact is not a local minimum of the distance between the surfaces when, moving from it
/// over its own mesh toward the other body's contact point, the distance falls faster than this
/// (m per m): a tilt of 0.1 mrad still counts as flat, as kFlatFraction does for a pair ...
inline constexpr double kLocalMinimumSlope = 1e-4;
/// ... and by more than rounding noise (m).
inline constexpr double kDistanceNoise = 1e-14;

/// Every triangle pair's closest features within `threshold`, in A's body frame, before the
/// Fig. 7 test and any merging. False (and `raw` empty) when the meshes interpenetrate.
bool CalcRawContacts(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                     const CollisionGeometry& b, const math::RigidTransform& X_WB, double threshold,
                     std::vector<RawContact>* raw);

/// The paper's Fig. 7 test: a contact on an edge or vertex of its triangle is real only if no
/// other triangle sharing that edge or vertex (nor its own triangle) leads nearer to the
/// contact's point on the other body, on either side — i.e. the point pair is a local minimum of
/// the distance between the two surfaces (within kLocalMinimumSlope). A triangle pair in isolation
/// can have its closest points on an edge that a neighbouring face hides, and their direction is
/// then no direction the bodies can push. `X_AB` places B's mesh in A's frame, where `contact` is.
bool IsLocalDistanceMinimum(const RawContact& contact, const CollisionGeometry& a,
                            const CollisionGeometry& b, const math::RigidTransform& X_AB);

}  // namespace graspsim::collision::internal
