#include <cctype>
#include <sstream>

#include <Eigen/QR>
#include <Eigen/SVD>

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
  for (std::size_t i = 0; i < text.size() && sentence.size() < 160; ++i) {
    const char c = std::isspace(static_cast<unsigned char>(text[i])) ? ' ' : text[i];
    if (c == ' ' && (sentence.empty() || sentence.back() == ' ')) continue;
    sentence += c;
    // A full stop ends the sentence; the point of a number ("113.5") does not.
    if (c == '.' && (i + 1 == text.size() || std::isspace(static_cast<unsigned char>(text[i + 1]))))
      break;
  }
  return sentence;
}

}  // namespace

int CalcAffineDimension(const std::vector<Wrench>& points) {
  if (points.size() < 2) return 0;
  Wrench mean = Wrench::Zero();
  for (const Wrench& w : points) mean += w;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix<double, Eigen::Dynamic, 6> centred(points.size(), 6);
  for (std::size_t i = 0; i < points.size(); ++i) centred.row(i) = (points[i] - mean).transpose();
  // Not the eigenvalues of the scatter matrix: those carry an absolute rounding of 1e-16 of the
  // largest, so a set flat to rounding (the wrenches of two contacts, exactly 5-D) looked 6-D.
  // The singular values of the centred points, through a QR that shrinks them to 6 × 6, are
  // accurate to 1e-16 of the largest, which resolves the 1e-10 thickness asked for.
  Eigen::Matrix<double, 6, 6> r = Eigen::Matrix<double, 6, 6>::Zero();
  if (points.size() >= 6) {
    r = Eigen::HouseholderQR<Eigen::Matrix<double, Eigen::Dynamic, 6>>(centred)
            .matrixQR()
            .topRows<6>()
            .triangularView<Eigen::Upper>();
  } else {
    r.topRows(points.size()) = centred;
  }
  const Wrench extents = Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>>(r).singularValues();
  const double largest = extents.maxCoeff();
  if (!(largest > 0)) return 0;
  // Singular values are lengths: the points are thinner than 1e-10 of their extent there.
  return static_cast<int>((extents.array() > 1e-10 * largest).count());
}

namespace {

/// One qhull run; false (with `problem` set) when qhull stops with an error.
bool RunQhull(const std::vector<double>& coordinates, bool with_volume, const char* options,
              ConvexHull6* hull) {
  orgQhull::Qhull qhull;
  std::ostringstream output, errors;
  qhull.setOutputStream(&output);
  qhull.setErrorStream(&errors);
  try {
    qhull.runQhull("", 6, static_cast<int>(coordinates.size() / 6), coordinates.data(), options);
    for (const orgQhull::QhullFacet& facet : qhull.facetList()) {
      const orgQhull::QhullHyperplane plane = facet.hyperplane();
      WrenchSpaceFacet out;
      for (int i = 0; i < 6; ++i) out.normal[i] = plane.coordinates()[i];
      out.offset = plane.offset();
      hull->facets.push_back(out);
    }
    for (const orgQhull::QhullVertex& vertex : qhull.vertexList())
      hull->vertices.push_back(static_cast<std::size_t>(vertex.point().id()));
    if (with_volume) hull->volume = qhull.volume();
    return true;
  } catch (const orgQhull::QhullError& error) {
    hull->facets.clear();
    hull->vertices.clear();
    hull->volume.reset();
    // qhull writes its message to the error stream; the exception may hold only the code.
    const std::string message = errors.str().empty() ? error.what() : errors.str();
    hull->problem = "qhull: " + FirstSentence(message);
    return false;
  }
}

}  // namespace

ConvexHull6 CalcConvexHull6(const std::vector<Wrench>& points, bool with_volume,
                            const char* options) {
  ConvexHull6 hull;
  if (with_volume) hull.volume = 0.0;
  // Flat input is the common degenerate grasp; qhull would say so too, but only after printing
  // a page of diagnostics into our buffer, and a joggled retry must not turn it into a thin hull.
  if (const int dimension = CalcAffineDimension(points); dimension < 6) {
    hull.problem = "the " + std::to_string(points.size()) + " wrenches span only " +
                   std::to_string(dimension) + " of the 6 wrench dimensions";
    return hull;
  }
  std::vector<double> coordinates;
  coordinates.reserve(points.size() * 6);
  for (const Wrench& w : points) coordinates.insert(coordinates.end(), w.data(), w.data() + 6);
  if (RunQhull(coordinates, with_volume, options, &hull)) return hull;
  const std::string first_problem = hull.problem;
  if (RunQhull(coordinates, with_volume, kJoggledQhullOptions, &hull)) {
    hull.problem.clear();
    return hull;
  }
  hull.problem = first_problem + "; joggled: " + hull.problem;
  if (with_volume) hull.volume = 0.0;
  return hull;
}

}  // namespace graspsim::grasp::internal
