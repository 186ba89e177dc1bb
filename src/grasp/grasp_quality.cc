#include "graspsim/grasp/grasp_quality.h"

#include <limits>

#include "graspsim/grasp/epsilon_search.h"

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
  const std::vector<ContactWrenches> wrenches = CalcGraspWrenches(grasp, options.cone_edges);
  if (options.space.volume) return CalcGraspQuality(BuildWrenchSpace(wrenches, options.space));
  EpsilonSearchOptions search_options;
  search_options.norm = options.space.norm;
  const EpsilonSearch search = SearchEpsilon(wrenches, search_options);
  if (!search.completed) {
    GraspQuality quality = CalcGraspQuality(BuildWrenchSpace(wrenches, options.space));
    quality.method = "qhull-fallback";
    return quality;
  }
  GraspQuality quality;
  quality.method = "search";
  quality.force_closure = search.force_closure;
  quality.epsilon = search.epsilon;
  if (search.force_closure) quality.epsilon_upper_bound = search.upper_bound;
  quality.worst_wrench = search.worst_wrench;
  quality.facets = search.facets;
  quality.points = search.vertices;
  quality.problem = search.problem;
  return quality;
}

}  // namespace graspsim::grasp
