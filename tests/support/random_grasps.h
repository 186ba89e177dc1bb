// Seeded random grasps of a sphere for grasp-quality tests and benchmarks (no gtest here: the
// benchmarks use it too).
#pragma once

#include <random>

#include "graspsim/grasp/contact_wrenches.h"

namespace graspsim::testing {

/// A point uniformly distributed on the unit sphere.
inline math::Vector3 RandomUnitVector(std::mt19937& random) {
  std::normal_distribution<double> normal(0, 1);
  math::Vector3 v;
  do v = math::Vector3(normal(random), normal(random), normal(random));
  while (v.norm() < 1e-6);
  return v.normalized();
}

/// `count` contacts at random points of a sphere of `radius` centred at `centre`, normals into
/// it, friction µ; torques about the centre scaled by the radius (the sphere's max radius).
inline grasp::GraspContacts RandomSphereGrasp(std::mt19937& random, int count, double mu,
                                              double radius = 0.05,
                                              const math::Vector3& centre = math::Vector3::Zero()) {
  grasp::GraspContacts grasp;
  grasp.p_FTorqueOrigin = centre;
  grasp.max_radius = radius;
  for (int i = 0; i < count; ++i) {
    const math::Vector3 out = RandomUnitVector(random);
    grasp::GraspContact contact;
    contact.p_F = centre + radius * out;
    contact.nhat_F = -out;
    contact.mu = mu;
    grasp.contacts.push_back(contact);
  }
  return grasp;
}

}  // namespace graspsim::testing
