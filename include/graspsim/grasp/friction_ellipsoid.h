// Sampling a friction ellipsoid (reference §5.5–5.6): the boundary of the set of friction loads
// a contact can carry per unit normal force, linearised as a few latitudes of directions. A
// soft finger's ellipsoid spans the two tangential forces and the torsional torque about the
// normal; its 20 edges are the ones GraspIt! uses for soft contacts.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace graspsim::grasp {

/// Directions at latitude `phi` (rad, −π/2 … π/2): `count` of them, θj = 2πj/count.
struct FrictionLatitude {
  double phi = 0;
  int count = 1;
};

/// The soft-finger sampling: φ = π/2, π/4, 0, −π/4, −π/2 with 1, 5, 8, 5, 1 directions.
const std::vector<FrictionLatitude>& SoftFingerLatitudes();

/// §5.5: for each latitude and θj, raw = (cos θ cos φ, sin θ cos φ, sin φ) divided by
/// sqrt(Σ (raw_k / e_k)²), so the edge lies on the ellipsoid with semi-axes e (all > 0). Edges in
/// latitude order.
std::vector<Eigen::Vector3d> SampleFrictionEllipsoid(const std::vector<FrictionLatitude>& latitudes,
                                                     const Eigen::Vector3d& eccentricities);

}  // namespace graspsim::grasp
