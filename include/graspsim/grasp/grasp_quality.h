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
  /// With "qhull" the hull's facets and the points it was built from; with "search" the facets
  /// and vertices of the inner polytope the search ended with (a part of the hull's boundary
  /// near the origin, triangulated, and the support points spanning it).
  int facets = 0;
  int points = 0;
  std::string problem;  ///< why there is no hull, empty when there is one
  /// "qhull": from the full hull (CalcGraspQuality, or EvaluateGrasp asked for the volume);
  /// "search": SearchEpsilon, without a hull; "qhull-fallback": the search gave up (never seen
  /// in tests) and the hull was built instead.
  std::string method = "qhull";
  /// "search" with force closure: the certificate's upper bound, ε ≤ h(worst_wrench) ≤ this,
  /// while `epsilon` is the lower bound; they differ by at most 1e-12 of the space's extent.
  std::optional<double> epsilon_upper_bound;
};

GraspQuality CalcGraspQuality(const WrenchSpace& space);

struct GraspQualityOptions {
  int cone_edges = 8;
  WrenchSpaceOptions space;
};

/// Contact wrenches → quality in one call: with space.volume through the full hull
/// (BuildWrenchSpace, qhull); without, force closure and ε by SearchEpsilon (epsilon_search.h),
/// which agrees with an unmerged hull to 1e-12 at a fraction of the cost and needs no L∞ points
/// (so space.max_points does not apply).
GraspQuality EvaluateGrasp(const GraspContacts& grasp, const GraspQualityOptions& options = {});

}  // namespace graspsim::grasp
