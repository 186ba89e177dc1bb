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

// The extremes over a shape that the speed bounds need. Distances from a point or an axis are
// convex in the point and the component along a direction is linear, so over a triangle all three
// peak at a corner: exact where a ball around a long sliver triangle is loose by half its length.
struct Ball {
  const math::Vector3& c;
  double radius;
  double MaxDistanceFrom(const math::Vector3& o) const { return (c - o).norm() + radius; }
  double MaxDistanceFromAxis(const math::Vector3& o, const math::Vector3& axis) const {
    math::Vector3 r = c - o;
    r -= r.dot(axis) * axis;
    return r.norm() + radius;
  }
  double MaxAbsAlong(const math::Vector3& o, const math::Vector3& k) const {
    return std::abs((c - o).dot(k)) + radius * k.norm();
  }
};

// An oriented box: its support along k is exact; distances use its enclosing ball.
struct Box {
  const fcl::OBBd& obb;
  double radius;
  double MaxDistanceFrom(const math::Vector3& o) const {
    return Ball{obb.To, radius}.MaxDistanceFrom(o);
  }
  double MaxDistanceFromAxis(const math::Vector3& o, const math::Vector3& axis) const {
    return Ball{obb.To, radius}.MaxDistanceFromAxis(o, axis);
  }
  double MaxAbsAlong(const math::Vector3& o, const math::Vector3& k) const {
    double support = std::abs((obb.To - o).dot(k));
    for (int i = 0; i < 3; ++i) support += obb.extent[i] * std::abs(obb.axis.col(i).dot(k));
    return support;
  }
};

struct Triangle {
  math::Vector3 corners[3];
  double MaxDistanceFrom(const math::Vector3& o) const {
    double m = 0;
    for (const auto& p : corners) m = std::max(m, (p - o).norm());
    return m;
  }
  double MaxDistanceFromAxis(const math::Vector3& o, const math::Vector3& axis) const {
    double m = 0;
    for (const auto& p : corners) {
      math::Vector3 r = p - o;
      r -= r.dot(axis) * axis;
      m = std::max(m, r.norm());
    }
    return m;
  }
  double MaxAbsAlong(const math::Vector3& o, const math::Vector3& k) const {
    double m = 0;
    for (const auto& p : corners) m = std::max(m, std::abs((p - o).dot(k)));
    return m;
  }
};

template <class Shape>
double SpeedOf(const PointSpeedBound& speed, const Shape& shape) {
  double bound = speed.linear;
  for (const auto& rotation : speed.rotations) {
    if (rotation.rate <= 0) continue;
    const double reach = rotation.about_axis
                             ? shape.MaxDistanceFromAxis(rotation.point_B, rotation.axis_B)
                             : shape.MaxDistanceFrom(rotation.point_B);
    bound += rotation.rate * (reach + rotation.slack);
  }
  return bound;
}

// Rates along n now, and how fast they can grow as n turns in the body frame (at
// angular_speed): each term's velocity vector is fixed in the body, so its component along n
// changes at most at its magnitude times that turning rate.
template <class Shape>
void SpeedAlong(const PointSpeedBound& speed, const Shape& shape, const math::Vector3& n_B,
                const math::Matrix3& R_WB, double* rate0, double* growth) {
  double rate = 0, grow = 0;
  if (speed.linear > 0) {
    if (speed.linear_direction.squaredNorm() > 0) {
      const double along = speed.linear_fixed_in_world ? speed.linear_direction.dot(R_WB * n_B)
                                                       : speed.linear_direction.dot(n_B);
      rate += speed.linear * std::abs(along);
      if (!speed.linear_fixed_in_world) grow += speed.linear * speed.angular_speed;
    } else {
      rate += speed.linear;
    }
  }
  for (const auto& rotation : speed.rotations) {
    if (rotation.rate <= 0) continue;
    if (!rotation.about_axis) {
      rate += rotation.rate * (shape.MaxDistanceFrom(rotation.point_B) + rotation.slack);
      continue;
    }
    // Velocity of p: rate · axis × (p − point); along n: rate · (p − point)·(n × axis).
    rate += rotation.rate * shape.MaxAbsAlong(rotation.point_B, n_B.cross(rotation.axis_B));
    grow += rotation.rate *
            (shape.MaxDistanceFromAxis(rotation.point_B, rotation.axis_B) + rotation.slack) *
            speed.angular_speed;
  }
  *rate0 = rate;
  *growth = grow;
}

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
        slack_(1 + relative_error),
        moving_a_(speed_a.moves()),
        moving_b_(speed_b.moves()) {}

  AdvanceBound Run(int hint_a, int hint_b) {
    if (a_.getNumBVs() == 0 || b_.getNumBVs() == 0) return {kInfinity, kInfinity, -1, -1, false};
    if (hint_a >= 0 && hint_a < a_.num_tris && hint_b >= 0 && hint_b < b_.num_tris)
      TestTriangles(hint_a, hint_b);
    if (!colliding_) Recurse(0, 0, Value(0, 0));
    if (colliding_) return {0, 0, best_a_, best_b_, true};
    return {std::max(0.0, best_step_ / slack_), best_distance_, best_a_, best_b_, false};
  }

 private:
  // Step for boxes (or triangles) at distance d whose closest points are p_A → q_A (A frame).
  double Step(int node_a, int node_b, double d, const fcl::Vector3d& p_A,
              const fcl::Vector3d& q_A) const {
    const auto& na = a_.getBV(node_a);
    const auto& nb = b_.getBV(node_b);
    if (na.isLeaf() && nb.isLeaf())
      return TriangleStep(na.primitiveId(), nb.primitiveId(), d, p_A, q_A);
    const double gap = d - floor_;
    if (gap <= 0) return gap;
    return StepFor(Box{na.bv.obb, na.bv.obb.extent.norm()}, Box{nb.bv.obb, nb.bv.obb.extent.norm()},
                   gap, p_A, q_A);
  }

  // Step for triangles (or their leaf boxes) at distance d, from the triangles' own corners.
  double TriangleStep(int triangle_a, int triangle_b, double d, const fcl::Vector3d& p_A,
                      const fcl::Vector3d& q_A) const {
    const double gap = d - floor_;
    if (gap <= 0) return gap;
    const Triangle ta = Corners(a_, triangle_a), tb = Corners(b_, triangle_b);
    return std::max(StepFor(ta, tb, gap, p_A, q_A), StepPerCorner(ta, tb, gap, p_A, q_A));
  }

  static Triangle Corners(const fcl::BVHModel<fcl::OBBRSSd>& model, int triangle) {
    const auto& t = model.tri_indices[triangle];
    return {{model.vertices[t[0]], model.vertices[t[1]], model.vertices[t[2]]}};
  }

  // A corner lying h behind its triangle's front plane (the plane through the closest point,
  // normal to the gap) has gap + h to travel, not gap. Every point of a triangle is safe while
  // its travel bound (convex in the point) stays below its room (affine in the point): a concave
  // margin, smallest at a corner, so the corners decide. A leaf's box holds its triangle, so the
  // triangle lies behind the boxes' front plane too. The gap is shared between the two triangles
  // in proportion to their fastest corners.
  double StepPerCorner(const Triangle& ta, const Triangle& tb, double gap, const fcl::Vector3d& p_A,
                       const fcl::Vector3d& q_A) const {
    const fcl::Vector3d pq = q_A - p_A;
    const double length = pq.norm();
    if (!(length > 1e-3 * (gap + floor_) && length > 1e-12)) return 0;
    const fcl::Vector3d n_A = pq / length;
    const fcl::Vector3d n_B = X_AB_.linear().transpose() * n_A;
    double rate_a[3], growth_a[3], rate_b[3], growth_b[3];
    double fastest_a = 0, fastest_b = 0;
    if (moving_a_)
      for (int i = 0; i < 3; ++i) {
        SpeedAlong(speed_a_, Ball{ta.corners[i], 0}, n_A, R_WA_, &rate_a[i], &growth_a[i]);
        fastest_a = std::max(fastest_a, rate_a[i] + growth_a[i]);
      }
    if (moving_b_)
      for (int i = 0; i < 3; ++i) {
        SpeedAlong(speed_b_, Ball{tb.corners[i], 0}, n_B, R_WB_, &rate_b[i], &growth_b[i]);
        fastest_b = std::max(fastest_b, rate_b[i] + growth_b[i]);
      }
    if (fastest_a + fastest_b <= 0) return kInfinity;
    const double share_a = fastest_a / (fastest_a + fastest_b);
    double step = kInfinity;
    if (moving_a_)
      for (int i = 0; i < 3; ++i) {
        const double room = std::max(0.0, n_A.dot(p_A - ta.corners[i])) + share_a * gap;
        step = std::min(step, TimeToTravel(rate_a[i], growth_a[i], room));
      }
    if (moving_b_)
      for (int i = 0; i < 3; ++i) {
        const double room =
            std::max(0.0, n_A.dot(X_AB_ * tb.corners[i] - q_A)) + (1 - share_a) * gap;
        step = std::min(step, TimeToTravel(rate_b[i], growth_b[i], room));
      }
    return step;
  }

  // Smallest s ≥ 0 with rate·s + growth·s²/2 = room (rate, growth ≥ 0).
  static double TimeToTravel(double rate, double growth, double room) {
    if (rate <= 0 && growth <= 0) return kInfinity;
    return 2 * room / (rate + std::sqrt(rate * rate + 2 * growth * room));
  }

  template <class ShapeA, class ShapeB>
  double StepFor(const ShapeA& shape_a, const ShapeB& shape_b, double gap, const fcl::Vector3d& p_A,
                 const fcl::Vector3d& q_A) const {
    const double speed = SpeedOf(speed_a_, shape_a) + SpeedOf(speed_b_, shape_b);
    if (speed <= 0) return kInfinity;
    double step = gap / speed;
    const fcl::Vector3d pq = q_A - p_A;
    const double length = pq.norm();
    if (length > 1e-3 * (gap + floor_) && length > 1e-12) {
      const fcl::Vector3d n_A = pq / length;
      double rate_a, growth_a, rate_b, growth_b;
      SpeedAlong(speed_a_, shape_a, n_A, R_WA_, &rate_a, &growth_a);
      SpeedAlong(speed_b_, shape_b, X_AB_.linear().transpose() * n_A, R_WB_, &rate_b, &growth_b);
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

  void TestTriangles(int ta, int tb) {
    fcl::Vector3d p, q;
    const double d = internal::TriangleDistance(a_, ta, b_, tb, X_AB_, &p, &q);
    if (d <= 0) colliding_ = true;
    if (d < best_distance_) {
      best_distance_ = d;
      best_a_ = ta;
      best_b_ = tb;
    }
    best_step_ = std::min(best_step_, TriangleStep(ta, tb, d, p, q));
  }

  void Recurse(int node_a, int node_b, double value) {
    if (colliding_ || value * slack_ >= best_step_) return;
    const auto& na = a_.getBV(node_a);
    const auto& nb = b_.getBV(node_b);
    if (na.isLeaf() && nb.isLeaf()) {
      TestTriangles(na.primitiveId(), nb.primitiveId());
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
  const bool moving_a_, moving_b_;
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
  SpeedAlong(*this, Ball{c_B, radius}, n_B, R_WB, rate0, growth);
}

double PointSpeedBound::SpeedOfBall(const math::Vector3& c_B, double radius) const {
  return SpeedOf(*this, Ball{c_B, radius});
}

AdvanceBound CalcAdvanceBound(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                              const PointSpeedBound& speed_a, const CollisionGeometry& b,
                              const math::RigidTransform& X_WB, const PointSpeedBound& speed_b,
                              double floor, double relative_error, int hint_a, int hint_b) {
  return AdvanceTraversal(a, speed_a, b, speed_b, X_WA, X_WB, floor, relative_error)
      .Run(hint_a, hint_b);
}

}  // namespace graspsim::collision
