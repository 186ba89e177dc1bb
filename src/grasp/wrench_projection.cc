#include "graspsim/grasp/wrench_projection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <Eigen/Geometry>

#include "grasp/internal_chebyshev_centre.h"
#include "grasp/internal_halfspace_intersection.h"
#include "graspsim/common/error.h"

namespace graspsim::grasp {
namespace {

using internal::HalfSpace3;

// §7.4: a facet this nearly perpendicular to the slice says nothing about the free coordinates.
constexpr double kFreeNormTolerance = 1e-11;
// Relative to the size of the space: the slack of the origin that makes it a safe interior
// point, the depth below which a slice counts as flat, and the distance at which two vertices
// are one or a vertex lies on a face plane.
constexpr double kOriginDepth = 1e-6;
constexpr double kFlatDepth = 1e-9;
constexpr double kVertexTolerance = 1e-8;

std::string Coordinate(int axis) {
  static const char* const kNames[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  return kNames[axis];
}

/// Vertices closer than `tolerance` become one (the first one kept).
std::vector<Eigen::Vector3d> MergeVertices(const std::vector<Eigen::Vector3d>& raw,
                                           double tolerance) {
  std::vector<Eigen::Vector3d> merged;
  for (const Eigen::Vector3d& v : raw) {
    const bool known = std::any_of(merged.begin(), merged.end(), [&](const Eigen::Vector3d& m) {
      return (m - v).norm() <= tolerance;
    });
    if (!known) merged.push_back(v);
  }
  return merged;
}

/// The boundary polygons: for each distinct plane the vertices on it, sorted by angle about
/// their centroid so that they run counter-clockwise about the outward normal.
std::vector<ProjectionFace> BuildFaces(const std::vector<HalfSpace3>& half_spaces,
                                       const std::vector<Eigen::Vector3d>& vertices,
                                       double tolerance) {
  std::vector<ProjectionFace> faces;
  std::set<std::vector<int>> seen;
  for (const HalfSpace3& h : half_spaces) {
    std::vector<int> on_plane;
    for (int i = 0; i < static_cast<int>(vertices.size()); ++i)
      if (std::abs(h.normal.dot(vertices[i]) + h.offset) <= tolerance) on_plane.push_back(i);
    if (on_plane.size() < 3 || !seen.insert(on_plane).second) continue;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int i : on_plane) centroid += vertices[i];
    centroid /= static_cast<double>(on_plane.size());
    const Eigen::Vector3d u = (vertices[on_plane[0]] - centroid).normalized();
    const Eigen::Vector3d w = h.normal.cross(u);
    auto angle = [&](int i) {
      const Eigen::Vector3d d = vertices[i] - centroid;
      return std::atan2(d.dot(w), d.dot(u));
    };
    std::sort(on_plane.begin(), on_plane.end(), [&](int a, int b) { return angle(a) < angle(b); });
    // Three vertices on a line are no face: a plane that only touches an edge.
    Eigen::Vector3d area = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < on_plane.size(); ++k)
      area += vertices[on_plane[k]].cross(vertices[on_plane[(k + 1) % on_plane.size()]]);
    if (area.dot(h.normal) <= tolerance * tolerance) continue;
    faces.push_back({on_plane, h.normal});
  }
  return faces;
}

}  // namespace

WrenchSlice ForceSpaceSlice(const Eigen::Vector3d& torque) {
  return {std::nullopt, std::nullopt, std::nullopt, torque[0], torque[1], torque[2]};
}

WrenchSlice TorqueSpaceSlice(const Eigen::Vector3d& force) {
  return {force[0], force[1], force[2], std::nullopt, std::nullopt, std::nullopt};
}

WrenchProjection ProjectWrenchSpace(const WrenchSpace& space, const WrenchSlice& slice) {
  WrenchProjection projection;
  projection.slice = slice;
  int free_count = 0;
  for (int axis = 0; axis < 6; ++axis) {
    if (!slice[axis]) {
      if (free_count < 3) projection.free_axes[free_count] = axis;
      ++free_count;
    } else if (!std::isfinite(*slice[axis])) {
      throw InputError("the fixed value of " + Coordinate(axis) + " must be finite");
    }
  }
  if (free_count != 3)
    throw InputError("a 3-D projection fixes exactly 3 of the 6 wrench coordinates, not " +
                     std::to_string(6 - free_count));
  if (space.facets.empty()) {
    projection.problem = "no wrench space hull: " + space.problem;
    return projection;
  }

  double scale = 0;
  for (const Wrench& w : space.points) scale = std::max(scale, w.norm());
  if (!(scale > 0)) scale = 1;

  std::vector<HalfSpace3> half_spaces;
  for (const WrenchSpaceFacet& facet : space.facets) {
    Eigen::Vector3d normal;
    double offset = facet.offset;
    for (int k = 0; k < 3; ++k) normal[k] = facet.normal[projection.free_axes[k]];
    for (int axis = 0; axis < 6; ++axis)
      if (slice[axis]) offset += facet.normal[axis] * *slice[axis];
    const double length = normal.norm();
    if (length <= kFreeNormTolerance) {
      if (offset > kFlatDepth * scale) {
        projection.problem = "the fixed values lie outside the wrench space";
        return projection;
      }
      continue;
    }
    half_spaces.push_back({normal / length, offset / length});
  }

  Eigen::Vector3d interior = Eigen::Vector3d::Zero();
  double origin_depth = std::numeric_limits<double>::infinity();
  for (const HalfSpace3& h : half_spaces) origin_depth = std::min(origin_depth, -h.offset);
  if (!(origin_depth > kOriginDepth * scale)) {
    const internal::ChebyshevCentre centre =
        internal::CalcChebyshevCentre(half_spaces, 10 * scale + 1);
    if (centre.radius < -kFlatDepth * scale) {
      projection.problem = "the slice misses the wrench space";
      return projection;
    }
    if (centre.radius <= kFlatDepth * scale) {
      projection.problem = "the slice only touches the wrench space (it is flat)";
      return projection;
    }
    interior = centre.centre;
  }

  const internal::HalfSpaceIntersection intersection =
      internal::CalcHalfSpaceIntersection(half_spaces, interior);
  if (!intersection.problem.empty()) {
    projection.problem = intersection.problem;
    return projection;
  }
  const double tolerance = kVertexTolerance * scale;
  projection.vertices = MergeVertices(intersection.vertices, tolerance);
  projection.faces = BuildFaces(half_spaces, projection.vertices, tolerance);
  if (projection.vertices.size() < 4 || projection.faces.size() < 4) {
    projection.vertices.clear();
    projection.faces.clear();
    projection.problem = "the slice only touches the wrench space (it is flat)";
  }
  return projection;
}

}  // namespace graspsim::grasp
