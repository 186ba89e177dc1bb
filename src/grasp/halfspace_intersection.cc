#include <sstream>

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacet.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullHyperplane.h>

#include "grasp/internal_halfspace_intersection.h"

namespace graspsim::grasp::internal {
namespace {

/// qhull's diagnostics run for pages; the first line names the error.
std::string FirstLine(const std::string& text) {
  const std::size_t end = text.find('\n');
  return text.substr(0, std::min<std::size_t>(end, 160));
}

}  // namespace

HalfSpaceIntersection CalcHalfSpaceIntersection(const std::vector<HalfSpace3>& half_spaces,
                                                const Eigen::Vector3d& interior) {
  HalfSpaceIntersection result;
  // qhull reads a half-space as its 3 normal coordinates followed by the offset, the same
  // n·x + offset ≤ 0 convention as its hull facets.
  std::vector<double> coordinates;
  coordinates.reserve(half_spaces.size() * 4);
  for (const HalfSpace3& h : half_spaces) {
    coordinates.insert(coordinates.end(), h.normal.data(), h.normal.data() + 3);
    coordinates.push_back(h.offset);
  }
  orgQhull::Qhull qhull;
  std::ostringstream output, errors;
  qhull.setOutputStream(&output);
  qhull.setErrorStream(&errors);
  qhull.setFeasiblePoint(
      orgQhull::Coordinates(std::vector<double>(interior.data(), interior.data() + 3)));
  try {
    qhull.runQhull("", 4, static_cast<int>(half_spaces.size()), coordinates.data(), "H");
    // Each facet of the dual hull is a vertex of the intersection: the dual of the facet
    // n·y + offset = 0 is y = −n/offset, relative to the interior point.
    for (const orgQhull::QhullFacet& facet : qhull.facetList()) {
      const orgQhull::QhullHyperplane plane = facet.hyperplane();
      if (!(plane.offset() < 0)) continue;  // a vertex at infinity: an unbounded direction
      Eigen::Vector3d vertex;
      for (int k = 0; k < 3; ++k) vertex[k] = interior[k] - plane.coordinates()[k] / plane.offset();
      result.vertices.push_back(vertex);
    }
  } catch (const orgQhull::QhullError& error) {
    result.vertices.clear();
    result.problem = "qhull: " + FirstLine(errors.str().empty() ? error.what() : errors.str());
  }
  return result;
}

}  // namespace graspsim::grasp::internal
