#include <sstream>

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacet.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullHyperplane.h>
#include <libqhullcpp/QhullPoint.h>
#include <libqhullcpp/QhullVertex.h>

#include "grasp/internal_convex_hull.h"

namespace graspsim::grasp::internal {
namespace {

/// qhull's error text starts with its code and sentence ("QH6154 Qhull precision error: initial
/// simplex is flat ...") and goes on for pages; its first sentence says what went wrong.
std::string FirstSentence(const std::string& text) {
  std::string sentence;
  for (char c : text) {
    if (c == '\n' || c == '\t') c = ' ';
    if (c == ' ' && (sentence.empty() || sentence.back() == ' ')) continue;
    sentence += c;
    if (c == '.' || sentence.size() >= 160) break;
  }
  return sentence;
}

}  // namespace

ConvexHull6 CalcConvexHull6(const std::vector<Wrench>& points, bool with_volume,
                            const char* options) {
  ConvexHull6 hull;
  if (points.size() < 7) {
    hull.problem = std::to_string(points.size()) + " wrenches cannot span 6 dimensions (7 needed)";
    if (with_volume) hull.volume = 0.0;
    return hull;
  }
  std::vector<double> coordinates;
  coordinates.reserve(points.size() * 6);
  for (const Wrench& w : points) coordinates.insert(coordinates.end(), w.data(), w.data() + 6);

  orgQhull::Qhull qhull;
  std::ostringstream output, errors;
  qhull.setOutputStream(&output);
  qhull.setErrorStream(&errors);
  try {
    qhull.runQhull("", 6, static_cast<int>(points.size()), coordinates.data(), options);
    for (const orgQhull::QhullFacet& facet : qhull.facetList()) {
      const orgQhull::QhullHyperplane plane = facet.hyperplane();
      WrenchSpaceFacet out;
      for (int i = 0; i < 6; ++i) out.normal[i] = plane.coordinates()[i];
      out.offset = plane.offset();
      hull.facets.push_back(out);
    }
    for (const orgQhull::QhullVertex& vertex : qhull.vertexList())
      hull.vertices.push_back(static_cast<std::size_t>(vertex.point().id()));
    if (with_volume) hull.volume = qhull.volume();
  } catch (const orgQhull::QhullError& error) {
    // Flat (lower-dimensional) input is the usual cause: that is an answer, not a failure.
    hull.facets.clear();
    hull.vertices.clear();
    hull.volume.reset();
    // qhull writes its message to the error stream; the exception may hold only the code.
    const std::string message = errors.str().empty() ? error.what() : errors.str();
    hull.problem = "qhull: " + FirstSentence(message);
  }
  if (with_volume && !hull.volume) hull.volume = 0.0;
  return hull;
}

}  // namespace graspsim::grasp::internal
