// 3-D slices of a grasp wrench space (reference §7.4): three of the six wrench coordinates are
// fixed at chosen values and the set of wrenches of the space with those values is a convex
// polytope in the other three, which can be drawn. Force space: torques fixed at 0, i.e. the
// forces the grasp resists without any torque; torque space the other way round.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "graspsim/grasp/wrench_space.h"

namespace graspsim::grasp {

/// Per wrench coordinate (fx fy fz tx ty tz): a value it is fixed at, or none when it is free.
/// Exactly three must be fixed.
using WrenchSlice = std::array<std::optional<double>, 6>;

/// Torques fixed at `torque` (0 by default): the slice in force space.
WrenchSlice ForceSpaceSlice(const Eigen::Vector3d& torque = Eigen::Vector3d::Zero());
/// Forces fixed at `force` (0 by default): the slice in torque space.
WrenchSlice TorqueSpaceSlice(const Eigen::Vector3d& force = Eigen::Vector3d::Zero());

/// One polygon of the slice's boundary.
struct ProjectionFace {
  /// Indices into WrenchProjection::vertices, counter-clockwise seen from outside.
  std::vector<int> vertices;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, pointing out
};

struct WrenchProjection {
  std::array<int, 3> free_axes{};  ///< which wrench coordinates x, y, z of the vertices are
  WrenchSlice slice;
  /// Coordinates in the free axes, in the wrench space's units (torques already divided by the
  /// max radius: multiply by it to draw at object scale as GraspIt! does).
  std::vector<Eigen::Vector3d> vertices;
  std::vector<ProjectionFace> faces;
  /// Why there are no vertices: no hull, a slice that misses the space or only touches it.
  std::string problem;

  bool empty() const { return vertices.empty(); }
};

/// Slices `space` (InputError unless exactly three coordinates are fixed, at finite values).
/// Each facet n·w + offset ≤ 0 becomes the 3-D half-space n_free·x + offset + n_fixed·c ≤ 0,
/// scaled to a unit normal; facets with |n_free| ≤ 1e-11 constrain only the fixed values and
/// either hold (dropped) or make the slice empty. The interior point qhull needs is the origin
/// when it is well inside, otherwise the slice's Chebyshev centre (a linear programme); a slice
/// thinner than 1e-9 in some direction is reported as flat, i.e. empty.
WrenchProjection ProjectWrenchSpace(const WrenchSpace& space, const WrenchSlice& slice);

}  // namespace graspsim::grasp
