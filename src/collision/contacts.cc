// Contact regions as the paper builds them (reference §5.2–5.4; where we differ from GraspIt!'s
// HEAD engine: docs/compatibility.md, "Contacts"). The rules, in order:
//  1. Interpenetration (any triangle pair at distance 0) or nothing within the threshold: empty.
//  2. Each triangle pair within the threshold gives the vertex–face and edge–edge point pairs
//     within 1 % of the threshold of its minimum distance: the corners of a face–face overlap
//     (3 to 6), the clipped end points of an edge along a face, else one point
//     (contact_features.cc). The normal is a face's normal where a point lies inside a face,
//     else the separation direction; always into A.
//  3. Fig. 7: a point survives only if, on both sides, neither its own triangle nor another
//     triangle sharing its edge or vertex leads nearer to the point's mate (by a slope above
//     1e-4): the pair must be a local minimum of the distance between the two surfaces.
//  4. Duplicates (both points within 1e-6 m, normals' dot > 1 − 1e-6) merge, the nearer kept.
//  5. Groups of normals with dot > 1 − 1e-3 keep their perimeter: the two end points of a
//     colinear group, the convex hull vertices of a planar one, seen along the group's normal.
// We do not merge contacts within 3 mm, nor drop points 0.32 mm apart, as HEAD does: the
// perimeter of an overlap is exact to the mesh, whatever its size.
#include "graspsim/collision/contacts.h"

#include <algorithm>
#include <cmath>

#include "collision/internal_collision_geometry.h"
#include "collision/internal_contact_reduction.h"
#include "collision/internal_contacts.h"

namespace graspsim::collision {
namespace internal {
namespace {

PlacedTriangle PlaceTriangle(const geometry::TriangleMesh& mesh, int triangle,
                             const math::RigidTransform& X) {
  PlacedTriangle placed;
  for (int k = 0; k < 3; ++k) {
    placed.vertex[k] = mesh.triangles[triangle][k];
    placed.p[k] = X * mesh.vertices[placed.vertex[k]];
  }
  return placed;
}

// Whether the contact's own triangle `own`, or another triangle of the mesh touching `feature`,
// leads from the contact point p toward `q` (the contact's point on the other body): its point c
// nearest q is nearer than `distance` by more than kLocalMinimumSlope · |c − p|. A slope rather
// than a distance, because near a minimum the distance changes only to second order. The own
// triangle matters too: a pair keeps points within the flat tolerance of its minimum, and of a
// pair tilted by more than that slope only those at the true closest distance are minima.
bool SurfaceLeadsNearer(const CollisionGeometry& geometry, const MeshFeature& feature, int own,
                        const math::RigidTransform& X, const math::Vector3& p,
                        const math::Vector3& q, double distance) {
  const auto& mesh = geometry.mesh();
  auto nearer = [&](int t) {
    const math::Vector3 c = ClosestPointOnTriangle(q, PlaceTriangle(mesh, t, X).p);
    const double gain = distance - (c - q).norm();
    return gain > kDistanceNoise && gain > kLocalMinimumSlope * (c - p).norm();
  };
  if (nearer(own)) return true;
  if (feature.kind == MeshFeature::Kind::kFace) return false;
  for (const int t : geometry.triangles_of_vertex(feature.vertex[0])) {
    if (t == own) continue;
    const auto& indices = mesh.triangles[t];
    if (feature.kind == MeshFeature::Kind::kEdge &&
        std::find(indices.begin(), indices.end(), feature.vertex[1]) == indices.end())
      continue;
    if (nearer(t)) return true;
  }
  return false;
}

}  // namespace

bool CalcRawContacts(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                     const CollisionGeometry& b, const math::RigidTransform& X_WB, double threshold,
                     std::vector<RawContact>* raw) {
  raw->clear();
  const auto pairs = CalcProximityPairs(a, X_WA, b, X_WB, threshold);
  for (const auto& pair : pairs)
    if (pair.distance <= 0) return false;
  const math::RigidTransform X_AB = X_WA.inverse() * X_WB;
  const math::RigidTransform X_AA = math::RigidTransform::Identity();
  for (const auto& pair : pairs)
    AppendClosestFeatures(PlaceTriangle(a.mesh(), pair.triangle_a, X_AA), pair.triangle_a,
                          PlaceTriangle(b.mesh(), pair.triangle_b, X_AB), pair.triangle_b,
                          threshold, kFlatFraction * threshold, raw);
  return true;
}

bool IsLocalDistanceMinimum(const RawContact& contact, const CollisionGeometry& a,
                            const CollisionGeometry& b, const math::RigidTransform& X_AB) {
  return !SurfaceLeadsNearer(a, contact.feature_a, contact.triangle_a,
                             math::RigidTransform::Identity(), contact.p_ACa, contact.p_ACb,
                             contact.distance) &&
         !SurfaceLeadsNearer(b, contact.feature_b, contact.triangle_b, X_AB, contact.p_ACb,
                             contact.p_ACa, contact.distance);
}

}  // namespace internal

std::vector<ContactGeometry> CalcContactRegion(const CollisionGeometry& a,
                                               const math::RigidTransform& X_WA,
                                               const CollisionGeometry& b,
                                               const math::RigidTransform& X_WB, double threshold) {
  std::vector<internal::RawContact> raw;
  if (!internal::CalcRawContacts(a, X_WA, b, X_WB, threshold, &raw)) return {};
  const math::RigidTransform X_AB = X_WA.inverse() * X_WB;
  std::vector<internal::RawContact> local_minima;
  for (const auto& contact : raw)
    if (internal::IsLocalDistanceMinimum(contact, a, b, X_AB)) local_minima.push_back(contact);
  std::vector<ContactGeometry> region;
  for (const auto& contact :
       internal::ReduceToPerimeter(internal::RemoveDuplicateContacts(local_minima)))
    region.push_back({X_WA * contact.p_ACa, X_WA * contact.p_ACb, X_WA.linear() * contact.nhat_A_A,
                      contact.distance});
  return region;
}

math::RigidTransform CalcContactFrame(const math::Vector3& p_W, const math::Vector3& nhat_W,
                                      const math::RigidTransform& X_WOwner) {
  const math::Vector3 n_B = X_WOwner.linear().transpose() * nhat_W;
  const math::Vector3 axis =
      std::abs(n_B.x()) > 1 - 1e-9 ? math::Vector3::UnitZ() : math::Vector3::UnitX();
  const math::Vector3 x_B = n_B.cross(axis).normalized();
  const math::Vector3 y_B = n_B.cross(x_B).normalized();
  math::RigidTransform X_WC = math::RigidTransform::Identity();
  X_WC.linear().col(0) = X_WOwner.linear() * x_B;
  X_WC.linear().col(1) = X_WOwner.linear() * y_B;
  X_WC.linear().col(2) = nhat_W;
  X_WC.translation() = p_W;
  return X_WC;
}

namespace {
void SetFrictionEdges(Contact* c, int edges) {
  c->friction_edges_W.clear();
  const math::Vector3 x = c->X_WC.linear().col(0), y = c->X_WC.linear().col(1);
  for (int k = 0; k < edges; ++k) {
    const double theta = 2 * M_PI * k / edges;
    c->friction_edges_W.push_back(c->nhat_W +
                                  c->mu_static * (std::cos(theta) * x + std::sin(theta) * y));
  }
}
}  // namespace

std::vector<Contact> FindContacts(const CollisionModel& model, int owner, int other,
                                  const std::vector<math::RigidTransform>& X_WBody,
                                  const multibody::MaterialTable& materials,
                                  const ContactOptions& options) {
  std::vector<Contact> contacts;
  const double mu_s = materials.static_friction(model.material(owner), model.material(other));
  const double mu_k = materials.kinetic_friction(model.material(owner), model.material(other));
  for (const auto& g :
       CalcContactRegion(model.geometry(owner), X_WBody[owner], model.geometry(other),
                         X_WBody[other], options.threshold)) {
    Contact c;
    c.body = owner;
    c.other = other;
    c.p_W = g.p_WA;
    c.p_other_W = g.p_WB;
    c.nhat_W = g.nhat_A_W;
    c.distance = g.distance;
    c.X_WC = CalcContactFrame(c.p_W, c.nhat_W, X_WBody[owner]);
    c.mu_static = mu_s;
    c.mu_kinetic = mu_k;
    SetFrictionEdges(&c, options.friction_edges);
    contacts.push_back(std::move(c));
  }
  return contacts;
}

Contact MateOf(const Contact& contact, const math::RigidTransform& X_WOther) {
  Contact mate = contact;
  std::swap(mate.body, mate.other);
  std::swap(mate.p_W, mate.p_other_W);
  mate.nhat_W = -contact.nhat_W;
  mate.X_WC = CalcContactFrame(mate.p_W, mate.nhat_W, X_WOther);
  SetFrictionEdges(&mate, static_cast<int>(contact.friction_edges_W.size()));
  return mate;
}

}  // namespace graspsim::collision
