// Pieces every traversal of two OBBRSS hierarchies shares: the transform type, the triangle
// distance of a leaf pair, and which node to split next (the larger box, stack-notes §3).
#pragma once

#include <array>
#include <utility>

#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>

#include "collision/internal_collision_geometry.h"

namespace graspsim::collision::internal {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

inline fcl::Transform3d ToFcl(const math::RigidTransform& X) {
  return fcl::Transform3d(X.matrix());
}

/// Distance between triangle ta of a and triangle tb of b placed at X_AB (b's frame → a's);
/// p and q, the closest points, come in a's frame. 0 when the triangles intersect.
inline double TriangleDistance(const Bvh& a, int ta, const Bvh& b, int tb,
                               const fcl::Transform3d& X_AB, fcl::Vector3d* p, fcl::Vector3d* q) {
  const auto& ia = a.tri_indices[ta];
  const auto& ib = b.tri_indices[tb];
  return fcl::detail::TriangleDistance<double>::triDistance(
      a.vertices[ia[0]], a.vertices[ia[1]], a.vertices[ia[2]], b.vertices[ib[0]], b.vertices[ib[1]],
      b.vertices[ib[2]], X_AB, *p, *q);
}

/// The two node pairs that replace (node_a, node_b) when it is not a leaf pair: the children of
/// the larger box (of a's when b's is a leaf), each paired with the other node.
inline std::array<std::pair<int, int>, 2> SplitNodePair(const Bvh& a, int node_a, const Bvh& b,
                                                        int node_b) {
  const auto& na = a.getBV(node_a);
  const auto& nb = b.getBV(node_b);
  if (nb.isLeaf() || (!na.isLeaf() && na.bv.size() > nb.bv.size()))
    return {{{na.leftChild(), node_b}, {na.rightChild(), node_b}}};
  return {{{node_a, nb.leftChild()}, {node_a, nb.rightChild()}}};
}

/// A node pair and the value a best-first traversal orders it by.
struct ValuedNodePair {
  int a = 0, b = 0;
  double value = 0;
};

/// SplitNodePair, the pair of smaller `value(a, b)` first: best-first traversals visit it first.
template <class Value>
std::array<ValuedNodePair, 2> SplitNodePairBestFirst(const Bvh& a, int node_a, const Bvh& b,
                                                     int node_b, const Value& value) {
  const auto [first, second] = SplitNodePair(a, node_a, b, node_b);
  ValuedNodePair x{first.first, first.second, value(first.first, first.second)};
  ValuedNodePair y{second.first, second.second, value(second.first, second.second)};
  if (y.value < x.value) std::swap(x, y);
  return {x, y};
}

}  // namespace graspsim::collision::internal
