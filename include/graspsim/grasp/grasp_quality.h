// Grasp quality from a wrench space (reference §7.2–7.3): force closure, the Ferrari–Canny ε
// (the radius of the largest origin-centred ball inside the space), the volume and the
// worst-case disturbance direction.
#pragma once

#include <optional>
#include <string>

#include "graspsim/grasp/wrench_space.h"

namespace graspsim::grasp {

struct GraspQuality {
  /// The origin is strictly inside the space: every facet offset is below −1e-10 (GraspIt!
  /// counts an offset of exactly 0 as closure; rounding makes that a coin toss).
  bool force_closure = false;
  /// min over facets of −offset when force closure, −1 otherwise (as GraspIt! reports it).
  double epsilon = -1;
  std::optional<double> volume;  ///< as WrenchSpace::volume
  /// The unit outward normal of the facet with the smallest −offset: with force closure the
  /// facet nearest the origin, the direction in which the grasp resists least (a disturbance
  /// along −worst_wrench pushes the object through that facet first); without, the facet the
  /// origin lies farthest outside of. Zero without a hull.
  Wrench worst_wrench = Wrench::Zero();
  int facets = 0;
  int points = 0;
  std::string problem;  ///< why there is no hull, empty when there is one
};

GraspQuality CalcGraspQuality(const WrenchSpace& space);

struct GraspQualityOptions {
  int cone_edges = 8;
  WrenchSpaceOptions space;
};

/// Contact wrenches → wrench space → quality in one call.
GraspQuality EvaluateGrasp(const GraspContacts& grasp, const GraspQualityOptions& options = {});

}  // namespace graspsim::grasp
