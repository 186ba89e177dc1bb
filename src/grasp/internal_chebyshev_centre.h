// The deepest point of a 3-D polyhedron given by half-spaces (its Chebyshev centre): the interior
// point a half-space intersection needs when the origin is not inside.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace graspsim::grasp::internal {

/// n · x + offset ≤ 0, n unit.
struct HalfSpace3 {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0;
};

struct ChebyshevCentre {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  /// The largest r with the ball of radius r about `centre` inside every half-space, capped by
  /// the box |x_k| ≤ bound. Negative: the half-spaces have no common point (then `centre` is the
  /// point that violates them least); about 0: they meet in a flat set only.
  double radius = 0;
};

/// Solves max r s.t. nᵢ·x + r ≤ −offsetᵢ (and the box |x_k| ≤ bound, which keeps the problem
/// bounded), a linear programme, with COIN-OR Clp.
ChebyshevCentre CalcChebyshevCentre(const std::vector<HalfSpace3>& half_spaces, double bound);

}  // namespace graspsim::grasp::internal
