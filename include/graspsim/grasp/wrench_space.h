// Grasp wrench spaces (reference §7.2): the convex hull, in the 6-D wrench space, of what unit
// contact forces can resist. L1: the hull of the union of the contact wrenches (the sum of the
// normal forces is at most 1). L∞: the hull of their Minkowski sum (each normal force at most 1),
// built from every choice of nothing or one edge wrench per contact.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "graspsim/grasp/contact_wrenches.h"

namespace graspsim::grasp {

enum class WrenchSpaceNorm { kL1, kLinf };

/// "L1" or "Linf".
const char* ToString(WrenchSpaceNorm norm);

/// A facet's supporting hyperplane, qhull's convention: normal · w + offset ≤ 0 inside, the
/// normal unit and pointing out (so offset < 0 when the origin is inside).
struct WrenchSpaceFacet {
  Wrench normal = Wrench::Zero();
  double offset = 0;
};

struct WrenchSpaceOptions {
  WrenchSpaceNorm norm = WrenchSpaceNorm::kL1;
  bool volume = false;  ///< computing the hull volume costs a pass over every facet
  /// The L∞ space has Π(mᵢ + 1) points; more than this is refused (InputError).
  std::size_t max_points = 200000;
};

struct WrenchSpace {
  std::vector<Wrench> points;  ///< the points the hull was built from
  /// Empty when the points span less than the full 6 dimensions (fewer than seven affinely
  /// independent wrenches, coplanar or parallel normals, ...): then `problem` says why.
  std::vector<WrenchSpaceFacet> facets;
  std::vector<std::size_t> vertices;  ///< indices into `points` of the hull's vertices
  std::optional<double> volume;       ///< when asked for; 0 without a hull
  std::string problem;

  /// Whether w satisfies every facet within `tolerance` (false without a hull).
  bool Contains(const Wrench& w, double tolerance) const;
};

/// The points of a wrench space of the given norm (the origin is among the L∞ points). Throws
/// InputError when there are more than options.max_points of them.
std::vector<Wrench> WrenchSpacePoints(const std::vector<ContactWrenches>& wrenches,
                                      const WrenchSpaceOptions& options);

/// Builds the hull with qhull (reentrant: safe on many threads at once; nothing is printed).
/// Degenerate input is no error: it gives a space without facets.
WrenchSpace BuildWrenchSpace(const std::vector<ContactWrenches>& wrenches,
                             const WrenchSpaceOptions& options);

}  // namespace graspsim::grasp
