// Seeded random rigid poses for property tests.
#pragma once

#include <random>

#include "graspsim/math/rigid_transform.h"

namespace graspsim::testing {

/// A uniformly random rotation (normalised Gaussian quaternion) at a uniformly random position in
/// the cube [−half_extent, half_extent]³.
inline math::RigidTransform RandomPose(std::mt19937_64& random, double half_extent) {
  std::uniform_real_distribution<double> position(-half_extent, half_extent);
  std::normal_distribution<double> gauss;
  math::Quaternion q(gauss(random), gauss(random), gauss(random), gauss(random));
  math::RigidTransform X = math::RigidTransform::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = math::Vector3(position(random), position(random), position(random));
  return X;
}

}  // namespace graspsim::testing
