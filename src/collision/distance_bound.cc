// Distance bounds for conservative advancement: a best-first traversal of both hierarchies that
// stops refining once no bounding-volume pair can beat the best triangle distance by more than a
// relative error, so a far pair costs a handful of box tests rather than a full distance query.
#include <algorithm>
#include <limits>

#include "collision/internal_bvh_traversal.h"

namespace graspsim::collision {
namespace {

using internal::ToFcl;

class BoundTraversal {
 public:
  BoundTraversal(const CollisionGeometry& a, const CollisionGeometry& b,
                 const math::RigidTransform& X_AB, double relative_error)
      : a_(*a.bvh()), b_(*b.bvh()), X_AB_(ToFcl(X_AB)), slack_(1 + relative_error) {}

  DistanceBound Run(int hint_a, int hint_b) {
    if (a_.getNumBVs() == 0 || b_.getNumBVs() == 0)
      return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
              false, -1, -1};
    if (hint_a >= 0 && hint_a < a_.num_tris && hint_b >= 0 && hint_b < b_.num_tris)
      TestTriangles(hint_a, hint_b);
    if (!colliding_) Recurse(0, 0, BvDistance(0, 0));
    if (colliding_) return {0, 0, true, best_a_, best_b_};
    return {best_ / slack_, best_, false, best_a_, best_b_};
  }

 private:
  double BvDistance(int node_a, int node_b) const {
    return fcl::distance(X_AB_.linear(), X_AB_.translation(), a_.getBV(node_a).bv,
                         b_.getBV(node_b).bv);
  }

  void TestTriangles(int ta, int tb) {
    fcl::Vector3d p, q;
    const double d = internal::TriangleDistance(a_, ta, b_, tb, X_AB_, &p, &q);
    if (d <= 0) colliding_ = true;
    if (d < best_) {
      best_ = d;
      best_a_ = ta;
      best_b_ = tb;
    }
  }

  void Recurse(int node_a, int node_b, double bv_distance) {
    if (colliding_ || bv_distance * slack_ >= best_) return;
    const auto& na = a_.getBV(node_a);
    const auto& nb = b_.getBV(node_b);
    if (na.isLeaf() && nb.isLeaf()) {
      TestTriangles(na.primitiveId(), nb.primitiveId());
      return;
    }
    for (const auto& next : internal::SplitNodePairBestFirst(
             a_, node_a, b_, node_b, [this](int x, int y) { return BvDistance(x, y); }))
      Recurse(next.a, next.b, next.value);
  }

  const fcl::BVHModel<fcl::OBBRSSd>& a_;
  const fcl::BVHModel<fcl::OBBRSSd>& b_;
  const fcl::Transform3d X_AB_;
  const double slack_;
  double best_ = std::numeric_limits<double>::infinity();
  int best_a_ = -1, best_b_ = -1;
  bool colliding_ = false;
};

// Depth-first search for any triangle pair within a distance; boxes farther apart are skipped.
class WithinSearch {
 public:
  WithinSearch(const CollisionGeometry& a, const CollisionGeometry& b,
               const math::RigidTransform& X_AB, double distance)
      : a_(*a.bvh()), b_(*b.bvh()), X_AB_(ToFcl(X_AB)), distance_(distance) {}

  bool Run() { return a_.getNumBVs() > 0 && b_.getNumBVs() > 0 && Recurse(0, 0); }

 private:
  bool Recurse(int node_a, int node_b) {
    const auto& na = a_.getBV(node_a);
    const auto& nb = b_.getBV(node_b);
    if (fcl::distance(X_AB_.linear(), X_AB_.translation(), na.bv, nb.bv) > distance_) return false;
    if (na.isLeaf() && nb.isLeaf()) {
      fcl::Vector3d p, q;
      return internal::TriangleDistance(a_, na.primitiveId(), b_, nb.primitiveId(), X_AB_, &p,
                                        &q) <= distance_;
    }
    const auto [first, second] = internal::SplitNodePair(a_, node_a, b_, node_b);
    return Recurse(first.first, first.second) || Recurse(second.first, second.second);
  }

  const fcl::BVHModel<fcl::OBBRSSd>& a_;
  const fcl::BVHModel<fcl::OBBRSSd>& b_;
  const fcl::Transform3d X_AB_;
  const double distance_;
};

}  // namespace

bool AreWithin(const CollisionGeometry& a, const math::RigidTransform& X_WA,
               const CollisionGeometry& b, const math::RigidTransform& X_WB, double distance) {
  return WithinSearch(a, b, X_WA.inverse() * X_WB, distance).Run();
}

DistanceBound CalcDistanceBound(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                                const CollisionGeometry& b, const math::RigidTransform& X_WB,
                                double relative_error, int hint_a, int hint_b) {
  return BoundTraversal(a, b, X_WA.inverse() * X_WB, relative_error).Run(hint_a, hint_b);
}

double CalcRootDistanceBound(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                             const CollisionGeometry& b, const math::RigidTransform& X_WB) {
  if (a.bvh()->getNumBVs() == 0 || b.bvh()->getNumBVs() == 0)
    return std::numeric_limits<double>::infinity();
  const fcl::Transform3d X_AB = ToFcl(X_WA.inverse() * X_WB);
  return fcl::distance(X_AB.linear(), X_AB.translation(), a.bvh()->getBV(0).bv,
                       b.bvh()->getBV(0).bv);
}

}  // namespace graspsim::collision
