// From raw contacts to a contact region: duplicates merged, groups of equal normals reduced to
// their perimeter.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "collision/internal_contact_features.h"

namespace graspsim::collision::internal {

/// Two raw contacts are one when both their points agree within this (m) ...
inline constexpr double kDuplicatePositionTolerance = 1e-6;
/// ... and their normals' dot product exceeds 1 − this.
inline constexpr double kDuplicateNormalTolerance = 1e-6;
/// Contacts whose normals' dot product exceeds 1 − this form one group (GraspIt!'s value).
inline constexpr double kGroupNormalTolerance = 1e-3;
/// A point within this (m) of a hull edge's line is on that edge, not a hull vertex.
inline constexpr double kHullLineTolerance = 1e-9;

/// Merges contacts that agree in both points and normal, keeping the nearer one; order kept.
std::vector<RawContact> RemoveDuplicateContacts(const std::vector<RawContact>& contacts);

/// Groups contacts by normal and keeps each group's perimeter: its end points when colinear,
/// else the vertices of the convex hull of its points on A, seen along the group normal.
std::vector<RawContact> ReduceToPerimeter(const std::vector<RawContact>& contacts);

/// Indices of the vertices of the convex hull of 2-D points, counter-clockwise, without points
/// within `line_tolerance` of a hull edge; two indices for colinear points, one for coincident.
std::vector<int> CalcConvexHull2d(const std::vector<Eigen::Vector2d>& points,
                                  double line_tolerance);

}  // namespace graspsim::collision::internal
