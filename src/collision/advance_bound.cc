// Conservative-advancement steps over both hierarchies: each bounding-volume pair gives the time
// its gap (minus the floor) takes to close, the smallest over the pairs is the step. The two boxes
// are convex, so the slab between their closest points separates everything inside them until
// their motion along that slab's normal n has used up the gap; that motion is bounded per box
// (boxes near a joint axis move slowly) and along n (a finger sliding past an object does not
// close on it), with the directional bound eroding as the bodies turn (a quadratic in the step),
// and never worse than the plain speed bound.
#include <algorithm>
#include <cmath>
#include <limits>

#include "collision/internal_bvh_traversal.h"

namespace graspsim::collision {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

using internal::ToFcl;

class AdvanceTraversal {
 public:
  AdvanceTraversal(const CollisionGeometry& a, const PointSpeedBound& speed_a,
                   const CollisionGeometry& b, const PointSpeedBound& speed_b,
                   const math::RigidTransform& X_WA, const math::RigidTransform& X_WB, double floor,
                   double relative_error)
      : a_(*a.bvh()),
        b_(*b.bvh()),
        speed_a_(speed_a),
        speed_b_(speed_b),
        X_AB_(ToFcl(X_WA.inverse() * X_WB)),
        R_WA_(X_WA.linear()),
        R_WB_(X_WB.linear()),
        floor_(floor),
        slack_(1 + relative_error) {}

  AdvanceBound Run(int hint_a, int hint_b) {
    if (a_.getNumBVs() == 0 || b_.getNumBVs() == 0) return {kInfinity, kInfinity, -1, -1, false};
    if (hint_a >= 0 && hint_a < a_.num_tris && hint_b >= 0 && hint_b < b_.num_tris)
      TestTriangles(hint_a, hint_b, 0, 0);
    if (!colliding_) Recurse(0, 0, Value(0, 0));
    if (colliding_) return {0, 0, best_a_, best_b_, true};
    return {std::max(0.0, best_step_ / slack_), best_distance_, best_a_, best_b_, false};
  }

 private:
  // Step for boxes (or triangles) at distance d whose closest points are p_A → q_A (A frame).
  double Step(int node_a, int node_b, double d, const fcl::Vector3d& p_A,
              const fcl::Vector3d& q_A) const {
    const double gap = d - floor_;
    if (gap <= 0) return gap;
    const auto& ball_a = a_.getBV(node_a).bv.obb;
    const auto& ball_b = b_.getBV(node_b).bv.obb;
    const double ra = ball_a.extent.norm(), rb = ball_b.extent.norm();
    const double speed = speed_a_.SpeedOfBall(ball_a.To, ra) + speed_b_.SpeedOfBall(ball_b.To, rb);
    if (speed <= 0) return kInfinity;
    double step = gap / speed;
    const fcl::Vector3d pq = q_A - p_A;
    const double length = pq.norm();
    if (length > 1e-3 * d && length > 1e-12) {
      const fcl::Vector3d n_A = pq / length;
      double rate_a, growth_a, rate_b, growth_b;
      speed_a_.SpeedOfBallAlong(ball_a.To, ra, n_A, R_WA_, &rate_a, &growth_a);
      speed_b_.SpeedOfBallAlong(ball_b.To, rb, X_AB_.linear().transpose() * n_A, R_WB_, &rate_b,
                                &growth_b);
      const double rate = rate_a + rate_b, growth = growth_a + growth_b;
      // Smallest s with rate·s + growth·s²/2 = gap.
      const double directional = 2 * gap / (rate + std::sqrt(rate * rate + 2 * growth * gap));
      step = std::max(step, directional);
    }
    return step;
  }

  double Value(int node_a, int node_b) const {
    const auto& bv_a = a_.getBV(node_a).bv.rss;
    const auto& bv_b = b_.getBV(node_b).bv.rss;
    fcl::Vector3d p, q;  // closest points of the two rectangles, in bv_a's frame
    const double d = fcl::distance(X_AB_.linear(), X_AB_.translation(), bv_a, bv_b, &p, &q);
    return Step(node_a, node_b, d, bv_a.axis * p + bv_a.To, bv_a.axis * q + bv_a.To);
  }

  void TestTriangles(int ta, int tb, int node_a, int node_b) {
    fcl::Vector3d p, q;
    const double d = internal::TriangleDistance(a_, ta, b_, tb, X_AB_, &p, &q);
    if (d <= 0) colliding_ = true;
    if (d < best_distance_) {
      best_distance_ = d;
      best_a_ = ta;
      best_b_ = tb;
    }
    best_step_ = std::min(best_step_, Step(node_a, node_b, d, p, q));
  }

  void Recurse(int node_a, int node_b, double value) {
    if (colliding_ || value * slack_ >= best_step_) return;
    const auto& na = a_.getBV(node_a);
    const auto& nb = b_.getBV(node_b);
    if (na.isLeaf() && nb.isLeaf()) {
      TestTriangles(na.primitiveId(), nb.primitiveId(), node_a, node_b);
      return;
    }
    for (const auto& next : internal::SplitNodePairBestFirst(
             a_, node_a, b_, node_b, [this](int x, int y) { return Value(x, y); }))
      Recurse(next.a, next.b, next.value);
  }

  const fcl::BVHModel<fcl::OBBRSSd>& a_;
  const fcl::BVHModel<fcl::OBBRSSd>& b_;
  const PointSpeedBound& speed_a_;
  const PointSpeedBound& speed_b_;
  const fcl::Transform3d X_AB_;
  const math::Matrix3 R_WA_, R_WB_;
  const double floor_;
  const double slack_;
  double best_step_ = kInfinity;
  double best_distance_ = kInfinity;
  int best_a_ = -1, best_b_ = -1;
  bool colliding_ = false;
};

}  // namespace

bool PointSpeedBound::moves() const {
  if (linear > 0) return true;
  for (const auto& rotation : rotations)
    if (rotation.rate > 0) return true;
  return false;
}

void PointSpeedBound::SpeedOfBallAlong(const math::Vector3& c_B, double radius,
                                       const math::Vector3& n_B, const math::Matrix3& R_WB,
                                       double* rate0, double* growth) const {
  // Rates along n now, and how fast they can grow as n turns in the body frame (at
  // angular_speed): each term's velocity vector is fixed in the body, so its component along n
  // changes at most at its magnitude times that turning rate.
  double rate = 0, grow = 0;
  if (linear > 0) {
    if (linear_direction.squaredNorm() > 0) {
      const double along =
          linear_fixed_in_world ? linear_direction.dot(R_WB * n_B) : linear_direction.dot(n_B);
      rate += linear * std::abs(along);
      if (!linear_fixed_in_world) grow += linear * angular_speed;
    } else {
      rate += linear;
    }
  }
  for (const auto& rotation : rotations) {
    if (rotation.rate <= 0) continue;
    math::Vector3 r = c_B - rotation.point_B;
    if (!rotation.about_axis) {
      rate += rotation.rate * (r.norm() + radius + rotation.slack);
      continue;
    }
    // Velocity of p: rate · axis × (p − point); along n: rate · (p − point)·(n × axis).
    const math::Vector3 n_cross_axis = n_B.cross(rotation.axis_B);
    rate += rotation.rate * (std::abs(r.dot(n_cross_axis)) + radius * n_cross_axis.norm());
    r -= r.dot(rotation.axis_B) * rotation.axis_B;
    grow += rotation.rate * (r.norm() + radius + rotation.slack) * angular_speed;
  }
  *rate0 = rate;
  *growth = grow;
}

double PointSpeedBound::SpeedOfBall(const math::Vector3& c_B, double radius) const {
  double speed = linear;
  for (const auto& rotation : rotations) {
    if (rotation.rate <= 0) continue;
    math::Vector3 r = c_B - rotation.point_B;
    if (rotation.about_axis) r -= r.dot(rotation.axis_B) * rotation.axis_B;
    speed += rotation.rate * (r.norm() + radius + rotation.slack);
  }
  return speed;
}

AdvanceBound CalcAdvanceBound(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                              const PointSpeedBound& speed_a, const CollisionGeometry& b,
                              const math::RigidTransform& X_WB, const PointSpeedBound& speed_b,
                              double floor, double relative_error, int hint_a, int hint_b) {
  return AdvanceTraversal(a, speed_a, b, speed_b, X_WA, X_WB, floor, relative_error)
      .Run(hint_a, hint_b);
}

}  // namespace graspsim::collision
