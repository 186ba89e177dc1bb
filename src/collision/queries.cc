// Collision, distance and proximity queries through FCL 0.7 (stack-notes §3).
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include "collision/internal_bvh_traversal.h"

namespace graspsim::collision {
namespace {

using internal::ToFcl;

// Stack-notes §3 variant B: recursion over both hierarchies, pruning bounding-volume pairs
// farther apart than the threshold, exact triangle distances at the leaves (in A's frame).
class ProximityTraversal {
 public:
  ProximityTraversal(const CollisionGeometry& a, const CollisionGeometry& b,
                     const math::RigidTransform& X_AB, double threshold)
      : a_(*a.bvh()), b_(*b.bvh()), X_AB_(ToFcl(X_AB)), threshold_(threshold) {}

  void Run(std::vector<TrianglePair>* pairs) {
    pairs_ = pairs;
    if (a_.getNumBVs() > 0 && b_.getNumBVs() > 0) Recurse(0, 0);
  }

 private:
  void Recurse(int node_a, int node_b) {
    const auto& na = a_.getBV(node_a);
    const auto& nb = b_.getBV(node_b);
    if (fcl::distance(X_AB_.linear(), X_AB_.translation(), na.bv, nb.bv) > threshold_) return;
    if (na.isLeaf() && nb.isLeaf()) {
      const int ta = na.primitiveId(), tb = nb.primitiveId();
      fcl::Vector3d p, q;
      const double d = internal::TriangleDistance(a_, ta, b_, tb, X_AB_, &p, &q);
      if (d <= threshold_) pairs_->push_back({ta, tb, d, p, q});
      return;
    }
    for (const auto& [child_a, child_b] : internal::SplitNodePair(a_, node_a, b_, node_b))
      Recurse(child_a, child_b);
  }

  const fcl::BVHModel<fcl::OBBRSSd>& a_;
  const fcl::BVHModel<fcl::OBBRSSd>& b_;
  const fcl::Transform3d X_AB_;
  const double threshold_;
  std::vector<TrianglePair>* pairs_ = nullptr;
};

}  // namespace

bool CalcCollision(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                   const CollisionGeometry& b, const math::RigidTransform& X_WB) {
  // Touching counts: a triangle pair at distance 0 (FCL's triangle distance is 0 for
  // intersecting triangles). Our early-exit search avoids fcl::CollisionObject, whose
  // constructor walks every vertex to build an AABB.
  return AreWithin(a, X_WA, b, X_WB, 0.0);
}

DistanceResult CalcDistance(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                            const CollisionGeometry& b, const math::RigidTransform& X_WB) {
  DistanceResult out;
  if (CalcCollision(a, X_WA, b, X_WB)) {
    out.colliding = true;
    return out;
  }
  const fcl::CollisionObjectd object_a(a.bvh(), ToFcl(X_WA)), object_b(b.bvh(), ToFcl(X_WB));
  fcl::DistanceRequestd request(true);  // nearest points (world frame in FCL 0.7)
  fcl::DistanceResultd result;
  fcl::distance(&object_a, &object_b, request, result);
  out.distance = result.min_distance;
  out.p_WA = result.nearest_points[0];
  out.p_WB = result.nearest_points[1];
  out.triangle_a = result.b1;
  out.triangle_b = result.b2;
  return out;
}

std::vector<TrianglePair> CalcProximityPairs(const CollisionGeometry& a,
                                             const math::RigidTransform& X_WA,
                                             const CollisionGeometry& b,
                                             const math::RigidTransform& X_WB, double threshold) {
  std::vector<TrianglePair> pairs;
  ProximityTraversal(a, b, X_WA.inverse() * X_WB, threshold).Run(&pairs);
  for (auto& pair : pairs) {  // nearest points come in A's frame
    pair.p_WA = X_WA * pair.p_WA;
    pair.p_WB = X_WA * pair.p_WB;
  }
  return pairs;
}

std::vector<std::pair<int, int>> FindCollisions(const CollisionModel& model,
                                                const std::vector<math::RigidTransform>& X_WBody) {
  std::vector<std::pair<int, int>> colliding;
  for (const auto& [a, b] : model.candidate_pairs())
    if (CalcCollision(model.geometry(a), X_WBody[a], model.geometry(b), X_WBody[b]))
      colliding.emplace_back(a, b);
  return colliding;
}

}  // namespace graspsim::collision
