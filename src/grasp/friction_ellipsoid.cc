#include "graspsim/grasp/friction_ellipsoid.h"

#include <cmath>

#include "graspsim/common/error.h"

namespace graspsim::grasp {

const std::vector<FrictionLatitude>& SoftFingerLatitudes() {
  static const std::vector<FrictionLatitude> kLatitudes = {
      {M_PI / 2, 1}, {M_PI / 4, 5}, {0, 8}, {-M_PI / 4, 5}, {-M_PI / 2, 1}};
  return kLatitudes;
}

std::vector<Eigen::Vector3d> SampleFrictionEllipsoid(const std::vector<FrictionLatitude>& latitudes,
                                                     const Eigen::Vector3d& eccentricities) {
  if (!(eccentricities.minCoeff() > 0) || !eccentricities.allFinite())
    throw InputError("friction ellipsoid semi-axes must be positive and finite");
  std::vector<Eigen::Vector3d> edges;
  for (const FrictionLatitude& latitude : latitudes) {
    if (latitude.count < 1) throw InputError("a friction ellipsoid latitude needs a direction");
    for (int j = 0; j < latitude.count; ++j) {
      const double theta = 2 * M_PI * j / latitude.count;
      const Eigen::Vector3d raw(std::cos(theta) * std::cos(latitude.phi),
                                std::sin(theta) * std::cos(latitude.phi), std::sin(latitude.phi));
      edges.push_back(raw / raw.cwiseQuotient(eccentricities).norm());
    }
  }
  return edges;
}

}  // namespace graspsim::grasp
