#include "graspsim/grasp/grasp_quality.h"

#include <limits>

namespace graspsim::grasp {
namespace {

// qhull's offsets carry rounding of about 1e-15; an origin this close to a facet (say, a vertex
// of an L∞ space of six frictionless contacts) is on the boundary, not inside.
constexpr double kBoundaryTolerance = 1e-10;

}  // namespace

GraspQuality CalcGraspQuality(const WrenchSpace& space) {
  GraspQuality quality;
  quality.volume = space.volume;
  quality.facets = static_cast<int>(space.facets.size());
  quality.points = static_cast<int>(space.points.size());
  quality.problem = space.problem;
  if (space.facets.empty()) return quality;
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& facet : space.facets)
    if (-facet.offset < nearest) {
      nearest = -facet.offset;
      quality.worst_wrench = facet.normal;
    }
  // Strictly inside: an origin on the boundary (offset 0) resists nothing in one direction.
  quality.force_closure = nearest > kBoundaryTolerance;
  quality.epsilon = quality.force_closure ? nearest : -1;
  return quality;
}

GraspQuality EvaluateGrasp(const GraspContacts& grasp, const GraspQualityOptions& options) {
  return CalcGraspQuality(
      BuildWrenchSpace(CalcGraspWrenches(grasp, options.cone_edges), options.space));
}

}  // namespace graspsim::grasp
