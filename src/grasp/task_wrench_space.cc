#include "graspsim/grasp/task_wrench_space.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "graspsim/common/error.h"

namespace graspsim::grasp {
namespace {

// Support values this small count as 0: the TWS does not reach out along that facet normal.
constexpr double kSupportTolerance = 1e-12;
// Facet offsets within this of 0 put the origin on the boundary, which is still inside: the
// same rounding band GraspQuality's force closure test allows.
constexpr double kOffsetTolerance = 1e-10;

TaskWrenchQuality CalcScale(const WrenchSpace& gws,
                            const std::function<double(const Wrench&)>& support) {
  TaskWrenchQuality quality;
  if (gws.facets.empty()) {
    quality.problem = "no grasp wrench space hull: " + gws.problem;
    return quality;
  }
  double upper = std::numeric_limits<double>::infinity();
  double lower = 0;
  for (int f = 0; f < static_cast<int>(gws.facets.size()); ++f) {
    const WrenchSpaceFacet& facet = gws.facets[f];
    const double h = support(facet.normal);
    if (h > kSupportTolerance) {
      const double bound = -facet.offset / h;
      if (bound < upper) {
        upper = bound;
        quality.limiting_facet = f;
      }
    } else if (h < -kSupportTolerance) {
      lower = std::max(lower, facet.offset / -h);
    } else if (facet.offset > kOffsetTolerance) {
      quality.problem =
          "the origin lies outside the grasp wrench space along a direction the task wrench "
          "space does not reach: no scale fits";
      quality.limiting_facet = -1;
      return quality;
    }
  }
  if (upper < lower) {
    quality.problem = upper < 0 ? "the grasp wrench space does not contain the origin"
                                : "no scale of the task wrench space fits inside the grasp "
                                  "wrench space";
    quality.limiting_facet = -1;
    return quality;
  }
  quality.scale = upper;
  return quality;
}

}  // namespace

double CalcSupport(const TaskWrenchPoints& tws, const Wrench& n) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Wrench& w : tws.wrenches) best = std::max(best, n.dot(w));
  return best;
}

double CalcSupport(const TaskWrenchEllipsoid& tws, const Wrench& n) {
  // max over |u| ≤ 1 of n·(c + A u) = n·c + |Aᵀn|, reached at u = Aᵀn / |Aᵀn|.
  return n.dot(tws.centre) + (tws.A.transpose() * n).norm();
}

TaskWrenchQuality CalcTaskWrenchQuality(const WrenchSpace& gws, const TaskWrenchPoints& tws) {
  if (tws.wrenches.empty()) throw InputError("the task wrench space has no wrenches");
  for (const Wrench& w : tws.wrenches)
    if (!w.allFinite()) throw InputError("task wrenches must be finite");
  return CalcScale(gws, [&](const Wrench& n) { return CalcSupport(tws, n); });
}

TaskWrenchQuality CalcTaskWrenchQuality(const WrenchSpace& gws, const TaskWrenchEllipsoid& tws) {
  if (!tws.centre.allFinite() || !tws.A.allFinite())
    throw InputError("the task wrench ellipsoid must be finite");
  return CalcScale(gws, [&](const Wrench& n) { return CalcSupport(tws, n); });
}

}  // namespace graspsim::grasp
