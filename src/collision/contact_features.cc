// Closest features of a triangle pair. The paper projects the other triangle onto a face's plane,
// clips it and projects back; the corners of that clipped polygon are exactly the other
// triangle's vertices over the face, the face's vertices over the other triangle and the
// crossings of their edges, i.e. the vertex–face and edge–edge closest-point pairs at the pair's
// minimum distance. We enumerate those directly, which needs no 2-D projection and gives the same
// points (and the one point of a vertex or edge contact) without a separate case analysis.
#include <algorithm>
#include <cmath>

#include "collision/internal_contact_features.h"

namespace graspsim::collision::internal {
namespace {

using math::Vector3;

// Unit outward normal of a counter-clockwise triangle; zero for a degenerate one.
Vector3 CalcFaceNormal(const PlacedTriangle& t) {
  const Vector3 n = (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]);
  const double length = n.norm();
  return length > 1e-30 ? Vector3(n / length) : Vector3::Zero();
}

double DistanceToSegment(const Vector3& q, const Vector3& p0, const Vector3& p1) {
  const Vector3 d = p1 - p0;
  const double length2 = d.squaredNorm();
  const double s = length2 > 0 ? std::clamp((q - p0).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (p0 + s * d - q).norm();
}

MeshFeature ClassifyPoint(const Vector3& q, const PlacedTriangle& t) {
  MeshFeature feature;
  for (int i = 0; i < 3; ++i)
    if ((q - t.p[i]).norm() <= kOnFeatureTolerance) {
      feature.kind = MeshFeature::Kind::kVertex;
      feature.vertex[0] = t.vertex[i];
      return feature;
    }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (DistanceToSegment(q, t.p[i], t.p[j]) <= kOnFeatureTolerance) {
      feature.kind = MeshFeature::Kind::kEdge;
      feature.vertex[0] = t.vertex[i];
      feature.vertex[1] = t.vertex[j];
      return feature;
    }
  }
  return feature;
}

// The projection of q onto the plane of t (unit normal n) if it falls inside t.
bool ProjectInside(const Vector3& q, const PlacedTriangle& t, const Vector3& n,
                   Vector3* projected) {
  *projected = q - (q - t.p[0]).dot(n) * n;
  const Vector3 e0 = t.p[1] - t.p[0], e1 = t.p[2] - t.p[0], r = *projected - t.p[0];
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1);
  const double d20 = r.dot(e0), d21 = r.dot(e1);
  const double denominator = d00 * d11 - d01 * d01;
  if (denominator <= 0) return false;
  const double v = (d11 * d20 - d01 * d21) / denominator;
  const double w = (d00 * d21 - d01 * d20) / denominator;
  constexpr double kSlack = 1e-12;  // on the boundary counts as inside
  return v >= -kSlack && w >= -kSlack && v + w <= 1 + kSlack;
}

struct PointPair {
  Vector3 on_a, on_b;
};

// Closest points of segments [p1, q1] and [p2, q2] (Ericson §5.1.9). Parallel segments have a
// segment of closest pairs; its two ends are among the end point projections we add.
void AppendSegmentClosestPoints(const Vector3& p1, const Vector3& q1, const Vector3& p2,
                                const Vector3& q2, std::vector<PointPair>* pairs) {
  const Vector3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  if (a <= 0 || e <= 0) return;  // welded meshes have no zero-length edges
  const double b = d1.dot(d2), c = d1.dot(r);
  const double denominator = a * e - b * b;
  if (denominator <= 1e-12 * a * e) {
    auto onto = [](const Vector3& q, const Vector3& p, const Vector3& d, double length2) {
      return Vector3(p + std::clamp((q - p).dot(d) / length2, 0.0, 1.0) * d);
    };
    pairs->push_back({p1, onto(p1, p2, d2, e)});
    pairs->push_back({q1, onto(q1, p2, d2, e)});
    pairs->push_back({onto(p2, p1, d1, a), p2});
    pairs->push_back({onto(q2, p1, d1, a), q2});
    return;
  }
  double s = std::clamp((b * f - c * e) / denominator, 0.0, 1.0);
  double t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1) {
    t = 1;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  pairs->push_back({p1 + s * d1, p2 + t * d2});
}

}  // namespace

void AppendClosestFeatures(const PlacedTriangle& a, int triangle_a, const PlacedTriangle& b,
                           int triangle_b, double threshold, double flat_tolerance,
                           std::vector<RawContact>* contacts) {
  std::vector<PointPair> pairs;
  pairs.reserve(21);
  const Vector3 n_a = CalcFaceNormal(a), n_b = CalcFaceNormal(b);
  Vector3 projected;
  for (const Vector3& vertex : b.p)
    if (!n_a.isZero() && ProjectInside(vertex, a, n_a, &projected))
      pairs.push_back({projected, vertex});
  for (const Vector3& vertex : a.p)
    if (!n_b.isZero() && ProjectInside(vertex, b, n_b, &projected))
      pairs.push_back({vertex, projected});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      AppendSegmentClosestPoints(a.p[i], a.p[(i + 1) % 3], b.p[j], b.p[(j + 1) % 3], &pairs);

  double minimum = threshold;
  for (const auto& pair : pairs) minimum = std::min(minimum, (pair.on_a - pair.on_b).norm());
  const double keep_below = std::min(threshold, minimum + flat_tolerance);
  for (const auto& pair : pairs) {
    RawContact contact;
    contact.distance = (pair.on_a - pair.on_b).norm();
    if (contact.distance > keep_below) continue;
    contact.p_ACa = pair.on_a;
    contact.p_ACb = pair.on_b;
    contact.triangle_a = triangle_a;
    contact.triangle_b = triangle_b;
    contact.feature_a = ClassifyPoint(pair.on_a, a);
    contact.feature_b = ClassifyPoint(pair.on_b, b);
    // A face on either side fixes the normal exactly; between edges and vertices it is the
    // separation direction. Oriented by the separation where that is measurable, so that a
    // mesh seen from its back still pushes the bodies apart.
    const Vector3 separation = pair.on_a - pair.on_b;
    Vector3 normal;
    if (contact.feature_a.kind == MeshFeature::Kind::kFace && !n_a.isZero()) {
      normal = -n_a;
    } else if (contact.feature_b.kind == MeshFeature::Kind::kFace && !n_b.isZero()) {
      normal = n_b;
    } else if (contact.distance > 0) {
      normal = separation / contact.distance;
    } else {
      normal = (n_b - n_a).normalized();
    }
    if (contact.distance > kOnFeatureTolerance && normal.dot(separation) < 0) normal = -normal;
    contact.nhat_A_A = normal;
    contacts->push_back(contact);
  }
}

Vector3 ClosestPointOnTriangle(const Vector3& q, const std::array<Vector3, 3>& t) {
  const Vector3 ab = t[1] - t[0], ac = t[2] - t[0], ap = q - t[0];
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return t[0];
  const Vector3 bp = q - t[1];
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return t[1];
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return t[0] + d1 / (d1 - d3) * ab;
  const Vector3 cp = q - t[2];
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return t[2];
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return t[0] + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return t[1] + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (t[2] - t[1]);
  const double denominator = 1 / (va + vb + vc);
  return t[0] + ab * (vb * denominator) + ac * (vc * denominator);
}

}  // namespace graspsim::collision::internal
