#include "graspsim/grasp/wrench_space.h"

#include "grasp/internal_convex_hull.h"
#include "graspsim/common/error.h"

namespace graspsim::grasp {
namespace {

std::vector<Wrench> UnionPoints(const std::vector<ContactWrenches>& wrenches) {
  std::vector<Wrench> points;
  for (const auto& contact : wrenches) points.insert(points.end(), contact.begin(), contact.end());
  return points;
}

/// Π(mᵢ + 1), refused before anything is allocated when it passes the limit.
std::size_t MinkowskiPointCount(const std::vector<ContactWrenches>& wrenches,
                                std::size_t max_points) {
  std::size_t count = 1;
  for (const auto& contact : wrenches) {
    count *= contact.size() + 1;  // cannot overflow: count ≤ max_points before, small factors
    if (count > max_points)
      throw InputError("the L-infinity wrench space of " + std::to_string(wrenches.size()) +
                       " contacts would have more than " + std::to_string(max_points) +
                       " points (the product over contacts of edges + 1); use fewer contacts or "
                       "cone edges, or the L1 space");
  }
  return count;
}

/// Every sum choosing nothing or one wrench of each contact.
std::vector<Wrench> MinkowskiPoints(const std::vector<ContactWrenches>& wrenches,
                                    std::size_t max_points) {
  std::vector<Wrench> points;
  points.reserve(MinkowskiPointCount(wrenches, max_points));
  points.push_back(Wrench::Zero());
  for (const auto& contact : wrenches) {
    const std::size_t before = points.size();
    for (const Wrench& w : contact)
      for (std::size_t i = 0; i < before; ++i) points.push_back(points[i] + w);
  }
  return points;
}

}  // namespace

const char* ToString(WrenchSpaceNorm norm) { return norm == WrenchSpaceNorm::kL1 ? "L1" : "Linf"; }

bool WrenchSpace::Contains(const Wrench& w, double tolerance) const {
  if (facets.empty()) return false;
  for (const auto& facet : facets)
    if (facet.normal.dot(w) + facet.offset > tolerance) return false;
  return true;
}

std::vector<Wrench> WrenchSpacePoints(const std::vector<ContactWrenches>& wrenches,
                                      const WrenchSpaceOptions& options) {
  return options.norm == WrenchSpaceNorm::kL1 ? UnionPoints(wrenches)
                                              : MinkowskiPoints(wrenches, options.max_points);
}

WrenchSpace BuildWrenchSpace(const std::vector<ContactWrenches>& wrenches,
                             const WrenchSpaceOptions& options) {
  WrenchSpace space;
  space.points = WrenchSpacePoints(wrenches, options);
  if (wrenches.empty()) {
    space.problem = "no contacts";
    if (options.volume) space.volume = 0.0;
    return space;
  }
  internal::ConvexHull6 hull = internal::CalcConvexHull6(space.points, options.volume);
  space.facets = std::move(hull.facets);
  space.vertices = std::move(hull.vertices);
  space.volume = hull.volume;
  space.problem = std::move(hull.problem);
  return space;
}

}  // namespace graspsim::grasp
