// The closest features of one triangle pair: the raw contacts a contact region is built from.
#pragma once

#include <array>
#include <vector>

#include "graspsim/math/rigid_transform.h"

namespace graspsim::collision::internal {

/// Where on its triangle a contact point lies: inside it, on one of its edges (the edge's two
/// mesh vertex ids) or at one of its vertices (vertex[0]).
struct MeshFeature {
  enum class Kind { kFace, kEdge, kVertex };
  Kind kind = Kind::kFace;
  int vertex[2] = {-1, -1};
};

/// A triangle placed in the working frame (mesh A's body frame), with its mesh vertex ids.
struct PlacedTriangle {
  std::array<math::Vector3, 3> p;
  std::array<int, 3> vertex{};
};

/// One closest-point pair of a triangle pair, expressed in A's body frame.
struct RawContact {
  math::Vector3 p_ACa = math::Vector3::Zero();      ///< the point Ca on A's surface
  math::Vector3 p_ACb = math::Vector3::Zero();      ///< the matching point Cb on B's surface
  math::Vector3 nhat_A_A = math::Vector3::UnitZ();  ///< unit, into A (B pushes A this way)
  double distance = 0;                              ///< |Ca − Cb| (m)
  int triangle_a = -1, triangle_b = -1;
  MeshFeature feature_a, feature_b;
};

/// A point farther than this (m) from every edge of its triangle lies inside it; one within it
/// of a vertex lies at that vertex.
inline constexpr double kOnFeatureTolerance = 1e-9;

/// Appends the closest-point pairs of triangles a and b (both in A's frame) that are within
/// `threshold`: the vertex–face and edge–edge pairs whose distance is within `flat_tolerance` of
/// the pair's minimum. These are the vertices of the pair's set of closest points, so a face
/// lying on a face gives the corners of the clipped overlap, an edge along a face its clipped end
/// points, anything else one point.
void AppendClosestFeatures(const PlacedTriangle& a, int triangle_a, const PlacedTriangle& b,
                           int triangle_b, double threshold, double flat_tolerance,
                           std::vector<RawContact>* contacts);

/// The point of triangle t closest to q (Ericson, Real-Time Collision Detection §5.1.5).
math::Vector3 ClosestPointOnTriangle(const math::Vector3& q, const std::array<math::Vector3, 3>& t);

}  // namespace graspsim::collision::internal
