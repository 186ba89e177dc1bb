#include "graspsim/grasp/contact_wrenches.h"

#include <cmath>
#include <string>

#include "graspsim/common/error.h"
#include "graspsim/grasp/friction_ellipsoid.h"

namespace graspsim::grasp {
namespace {

// Normals read from files are rounded; anything farther from unit length is a caller's mistake.
constexpr double kUnitTolerance = 1e-6;

}  // namespace

math::Matrix3 CalcContactAxes(const math::Vector3& nhat_F) {
  // §5.3: the frame follows the body's x axis unless the normal is (nearly) parallel to it.
  const math::Vector3 reference = std::abs(nhat_F.dot(math::Vector3::UnitX())) > 1 - 1e-9
                                      ? math::Vector3::UnitZ()
                                      : math::Vector3::UnitX();
  const math::Vector3 x = nhat_F.cross(reference).normalized();
  const math::Vector3 y = nhat_F.cross(x).normalized();
  math::Matrix3 R_FC;
  R_FC << x, y, nhat_F;
  return R_FC;
}

ContactWrenches CalcContactWrenches(const GraspContact& contact,
                                    const math::Vector3& p_FTorqueOrigin, double max_radius,
                                    int cone_edges) {
  const math::Vector3 lever = contact.p_F - p_FTorqueOrigin;
  auto wrench_of = [&](const math::Vector3& force, double torsion = 0) {
    Wrench w;
    w << force, (lever.cross(force) + torsion * contact.nhat_F) / max_radius;
    return w;
  };
  if (contact.mu == 0) return {wrench_of(contact.nhat_F)};
  const math::Matrix3 R_FC = contact.R_FC ? *contact.R_FC : CalcContactAxes(contact.nhat_F);
  ContactWrenches wrenches;
  if (contact.torsion > 0) {
    // Sampled on the unit sphere and scaled, not with the semi-axes as §5.5's eccentricities:
    // that radial projection mixes a force ratio with a length, so its directions would depend
    // on the length unit (docs/compatibility.md).
    for (const Eigen::Vector3d& edge :
         SampleFrictionEllipsoid(SoftFingerLatitudes(), Eigen::Vector3d::Ones())) {
      const math::Vector3 force =
          contact.nhat_F + contact.mu * (edge.x() * R_FC.col(0) + edge.y() * R_FC.col(1));
      wrenches.push_back(wrench_of(force, contact.torsion * edge.z()));
    }
    return wrenches;
  }
  wrenches.reserve(cone_edges);
  for (int k = 0; k < cone_edges; ++k) {
    const double theta = 2 * M_PI * k / cone_edges;
    const math::Vector3 force = contact.nhat_F + contact.mu * (std::cos(theta) * R_FC.col(0) +
                                                               std::sin(theta) * R_FC.col(1));
    wrenches.push_back(wrench_of(force));
  }
  return wrenches;
}

std::vector<ContactWrenches> CalcGraspWrenches(const GraspContacts& grasp, int cone_edges) {
  if (cone_edges < 1)
    throw InputError("a friction cone needs at least 1 edge, not " + std::to_string(cone_edges));
  if (!(grasp.max_radius > 0) || !std::isfinite(grasp.max_radius))
    throw InputError("the torque scale (max radius) must be positive and finite, not " +
                     std::to_string(grasp.max_radius));
  std::vector<ContactWrenches> wrenches;
  for (size_t i = 0; i < grasp.contacts.size(); ++i) {
    const GraspContact& contact = grasp.contacts[i];
    const std::string which = "contact " + std::to_string(i);
    if (!(std::abs(contact.nhat_F.norm() - 1) < kUnitTolerance))
      throw InputError(which + ": the normal must be a unit vector");
    if (!(contact.mu >= 0) || !std::isfinite(contact.mu))
      throw InputError(which + ": the friction coefficient must be >= 0 and finite");
    if (!(contact.torsion >= 0) || !std::isfinite(contact.torsion))
      throw InputError(which + ": the torsional friction limit must be >= 0 and finite");
    if (contact.torsion > 0 && contact.mu == 0)
      throw InputError(which + ": a torsional friction limit needs a friction coefficient > 0");
    if (!contact.p_F.allFinite()) throw InputError(which + ": the position must be finite");
    wrenches.push_back(
        CalcContactWrenches(contact, grasp.p_FTorqueOrigin, grasp.max_radius, cone_edges));
  }
  return wrenches;
}

}  // namespace graspsim::grasp
