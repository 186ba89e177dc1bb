// Contact wrenches (reference §7.1): the boundary wrenches of each contact's linearised friction
// cone, for a unit normal force, with torques divided by the object's maximum radius so that
// force and torque are commensurate. Plain data in, plain data out: testable without a world.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "graspsim/math/rigid_transform.h"

namespace graspsim::grasp {

/// [force; torque / max_radius], dimensionless for a unit normal force.
using Wrench = Eigen::Matrix<double, 6, 1>;
/// The boundary wrenches of one contact.
using ContactWrenches = std::vector<Wrench>;

/// A point contact on the object, in one frame F of the caller's choice (the object's own frame
/// when built by ObjectGraspFromContacts). Any length unit, as long as it is the unit of the
/// grasp's torque origin and max radius.
struct GraspContact {
  math::Vector3 p_F = math::Vector3::Zero();      ///< contact position
  math::Vector3 nhat_F = math::Vector3::UnitZ();  ///< unit normal, pointing into the object
  double mu = 0;                                  ///< static (Coulomb) friction coefficient
  /// Tangent axes of the contact frame: columns x, y, z with z = nhat. None: the rule of §5.3
  /// from F's x axis (CalcContactAxes).
  std::optional<math::Matrix3> R_FC;
  /// Soft finger (§5.6) when > 0: the largest torsional friction torque about the normal per
  /// unit normal force, a length in the unit of p_F (see soft_finger.h for where it comes from).
  /// It needs µ > 0: torsional friction is friction.
  double torsion = 0;
};

/// Contacts plus the torque reference of the object they touch.
struct GraspContacts {
  std::vector<GraspContact> contacts;
  math::Vector3 p_FTorqueOrigin = math::Vector3::Zero();  ///< the object's centre of mass
  double max_radius = 1;  ///< > 0: farthest mesh vertex from the centre of mass
};

/// The contact frame axes of §5.3 for a unit normal in frame F: x = normalize(nhat × X_F) (× Z_F
/// when nhat is within 1e-9 of ±X_F), y = nhat × x, z = nhat; columns x, y, z.
math::Matrix3 CalcContactAxes(const math::Vector3& nhat_F);

/// Wrenches of one contact with a pyramid of `cone_edges` (≥ 1) edges f_k = nhat + µ(cos θk x +
/// sin θk y), θk = 2πk/m, each w_k = [f_k; (p − origin) × f_k / max_radius]. A frictionless
/// contact (µ = 0) has one wrench, its normal force: the m edges would all coincide.
/// A soft finger (torsion > 0) ignores `cone_edges`: its 20 edges (u, v, s) sample the unit
/// sphere at SoftFingerLatitudes and scale to the friction ellipsoid with semi-axes (µ, µ,
/// torsion): f = nhat + µ(u x + v y), torque (p − origin) × f + torsion · s · nhat, over
/// max_radius.
ContactWrenches CalcContactWrenches(const GraspContact& contact,
                                    const math::Vector3& p_FTorqueOrigin, double max_radius,
                                    int cone_edges);

/// CalcContactWrenches for every contact of the grasp, in contact order. Throws InputError for
/// a non-positive max radius or edge count, a non-unit normal or a negative µ.
std::vector<ContactWrenches> CalcGraspWrenches(const GraspContacts& grasp, int cone_edges);

}  // namespace graspsim::grasp
