// Interim contact determination: one contact per triangle pair within the threshold (replaced by
// the paper's contact regions).
#include "graspsim/collision/contacts.h"

#include <cmath>

#include "collision/internal_collision_geometry.h"

namespace graspsim::collision {

std::vector<ContactGeometry> CalcContactRegion(const CollisionGeometry& a,
                                               const math::RigidTransform& X_WA,
                                               const CollisionGeometry& b,
                                               const math::RigidTransform& X_WB, double threshold) {
  std::vector<ContactGeometry> region;
  for (const auto& pair : CalcProximityPairs(a, X_WA, b, X_WB, threshold)) {
    if (pair.distance <= 0) return {};
    region.push_back({pair.p_WA, pair.p_WB, (pair.p_WA - pair.p_WB).normalized(), pair.distance});
  }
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
