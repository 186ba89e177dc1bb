// Seeded random grasps of spheres, boxes and ellipsoids with varied friction, cone edges,
// torque origins and torque scales, for tests that compare two ways of grading a grasp.
#pragma once

#include <cmath>
#include <random>

#include "graspsim/grasp/contact_wrenches.h"
#include "random_grasps.h"

namespace graspsim::testing {

struct RandomShapeGrasp {
  grasp::GraspContacts grasp;
  int cone_edges = 8;
};

/// `count` contacts on a random sphere, box or ellipsoid (normals into it). µ is uniform in
/// [0, 1.2] and exactly 0 for about one contact in six; the torque origin is off the centre by
/// up to a third of the size and the max radius between half and twice the size.
inline RandomShapeGrasp RandomGraspOfRandomShape(std::mt19937& random, int count) {
  std::uniform_real_distribution<double> unit(0, 1);
  RandomShapeGrasp out;
  out.cone_edges = 4 + static_cast<int>(random() % 5);
  const math::Vector3 half(0.2 + unit(random), 0.2 + unit(random), 0.2 + unit(random));
  const int shape = static_cast<int>(random() % 3);
  for (int i = 0; i < count; ++i) {
    grasp::GraspContact contact;
    if (shape == 0) {  // a sphere of radius half.x()
      const math::Vector3 u = RandomUnitVector(random);
      contact.p_F = half.x() * u;
      contact.nhat_F = -u;
    } else if (shape == 1) {  // a box of half-extents `half`
      const int axis = static_cast<int>(random() % 3);
      const double sign = random() % 2 ? 1.0 : -1.0;
      for (int k = 0; k < 3; ++k) contact.p_F[k] = (2 * unit(random) - 1) * half[k];
      contact.p_F[axis] = sign * half[axis];
      contact.nhat_F = -sign * math::Vector3::Unit(axis);
    } else {  // an ellipsoid of semi-axes `half`
      const math::Vector3 u = RandomUnitVector(random);
      contact.p_F = half.cwiseProduct(u);
      contact.nhat_F = -u.cwiseQuotient(half).normalized();
    }
    contact.mu = random() % 6 == 0 ? 0.0 : 1.2 * unit(random);
    out.grasp.contacts.push_back(contact);
  }
  const double size = half.maxCoeff();
  out.grasp.p_FTorqueOrigin = size / 3 * (2 * unit(random) - 1) * RandomUnitVector(random);
  out.grasp.max_radius = size * (0.5 + 1.5 * unit(random));
  return out;
}

}  // namespace graspsim::testing
