// The one place qhull is called. Each call owns its own qhull instance (qhull_r, reentrant), so
// calls on different threads need no lock; qhull's messages go to a string, never to stderr.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graspsim/grasp/wrench_space.h"

namespace graspsim::grasp::internal {

struct ConvexHull6 {
  std::vector<WrenchSpaceFacet> facets;  ///< empty when qhull could not build a 6-D hull
  std::vector<std::size_t> vertices;     ///< indices of the input points that are hull vertices
  std::optional<double> volume;
  std::string problem;  ///< qhull's first message line when it failed
};

/// qhull options: Qx (exact pre-merges) as GraspIt!, but not its C-0.0001 (merge facets whose
/// centrums are within 1e-4): the merged hyperplanes put ε up to 3e-3 (relative) off, flip a
/// borderline force-closure verdict and under-report volumes (docs/adr/0005-fast-epsilon.md).
/// Without it qhull merges only facets coplanar to rounding, and is no slower on wrench sets.
/// GraspIt!'s output options Pp and n only shape printed output. Q12: qhull 2019 and later stop
/// with "wide merge ... (dupridge)" on the many nearly coincident ridges of an L∞ space, a check
/// the qhull GraspIt! was built with did not make; Q12 merges on as that qhull did. No QJ
/// (HEAD's joggle): flat input must stay flat, so that a grasp that cannot resist every wrench is
/// reported as such instead of as a thin hull.
inline constexpr const char* kQhullOptions = "Qx Q12";
/// Even with Q12, qhull 8 sometimes gives up on the many nearly coincident ridges of an L∞
/// space ("QH6271 topology error ... wide merge"). Points that do span 6-D are then hulled
/// again with their input joggled (GraspIt! HEAD's QJ), which never needs merging.
inline constexpr const char* kJoggledQhullOptions = "QJ";

/// The dimension of the affine hull of `points` (0 for none or one point): the number of
/// principal axes of the centred points whose extent (singular value) is above 1e-10 of the
/// largest.
int CalcAffineDimension(const std::vector<Wrench>& points);

/// The hull of `points` in 6-D; no hull (and `problem` says why) when they span less than 6-D.
/// `options` replace kQhullOptions for the first run (tests use an unmerged hull as reference).
ConvexHull6 CalcConvexHull6(const std::vector<Wrench>& points, bool with_volume,
                            const char* options = kQhullOptions);

}  // namespace graspsim::grasp::internal
