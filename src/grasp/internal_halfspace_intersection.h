// The second place qhull is called: the intersection of 3-D half-spaces (qhull's H mode), for the
// 3-D slices of a wrench space. Like CalcConvexHull6, each call owns its qhull instance.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "grasp/internal_chebyshev_centre.h"

namespace graspsim::grasp::internal {

struct HalfSpaceIntersection {
  /// The polytope's vertices, one per facet of qhull's dual hull: a vertex on more than three
  /// planes can come out more than once when rounding splits its dual facet.
  std::vector<Eigen::Vector3d> vertices;
  std::string problem;  ///< qhull's first message line when it failed
};

/// The vertices of {x : n·x + offset ≤ 0 for every half-space}; `interior` must lie strictly
/// inside every one of them (qhull dualises about it).
HalfSpaceIntersection CalcHalfSpaceIntersection(const std::vector<HalfSpace3>& half_spaces,
                                                const Eigen::Vector3d& interior);

}  // namespace graspsim::grasp::internal
