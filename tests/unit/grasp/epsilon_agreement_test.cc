// The support search (epsilon_search.h) against qhull's full hull on 10,000 seeded random grasps.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "grasp/internal_convex_hull.h"
#include "graspsim/grasp/epsilon_search.h"
#include "graspsim/grasp/grasp_quality.h"
#include "random_shape_grasps.h"

namespace graspsim::grasp {
namespace {

/// max over the space of u·w, straight from the definition (not the search's code).
double SupportValue(const std::vector<ContactWrenches>& wrenches, WrenchSpaceNorm norm,
                    const Wrench& u) {
  double value = norm == WrenchSpaceNorm::kL1 ? -std::numeric_limits<double>::infinity() : 0.0;
  for (const auto& contact : wrenches) {
    double best = norm == WrenchSpaceNorm::kL1 ? -std::numeric_limits<double>::infinity() : 0.0;
    for (const Wrench& w : contact) best = std::max(best, u.dot(w));
    value = norm == WrenchSpaceNorm::kL1 ? std::max(value, best) : value + best;
  }
  return value;
}

struct QhullEpsilon {
  bool force_closure = false;
  double epsilon = -1;
  double nearest = 0;  ///< the smallest −offset, whatever its sign
  Wrench normal = Wrench::Zero();
};

QhullEpsilon QhullQuality(const std::vector<ContactWrenches>& wrenches, WrenchSpaceNorm norm,
                          const char* qhull_options) {
  WrenchSpaceOptions options;
  options.norm = norm;
  WrenchSpace space;
  space.points = WrenchSpacePoints(wrenches, options);
  internal::ConvexHull6 hull = internal::CalcConvexHull6(space.points, false, qhull_options);
  space.facets = std::move(hull.facets);
  const GraspQuality quality = CalcGraspQuality(space);
  QhullEpsilon out{quality.force_closure, quality.epsilon, 0, quality.worst_wrench};
  for (const auto& facet : space.facets)
    if (facet.normal == quality.worst_wrench) out.nearest = -facet.offset;
  return out;
}

// The reference is qhull without GraspIt!'s C-0.0001: with it qhull merges facets whose centrums
// are within 1e-4, and the merged hyperplanes put its ε up to ~1e-4 (relative) off in either
// direction (below, they are checked against the support function and found wrong every time).
// "Qx Q12" keeps qhull's default merging of facets coplanar to rounding only.
constexpr const char* kExactQhullOptions = "Qx Q12";

/// 2–16 contacts, most of them few: qhull's cost grows with the facet count, thousands for ten
/// contacts and more, and the test must stay well under a minute (also under ASan). One grasp
/// in five has 7–16 contacts, one in twenty 11–16.
int ContactCount(std::mt19937& random) {
  const int band = static_cast<int>(random() % 20);
  if (band == 0) return 11 + static_cast<int>(random() % 6);
  if (band < 4) return 7 + static_cast<int>(random() % 4);
  return 2 + static_cast<int>(random() % 5);
}

TEST(EpsilonAgreement, TenThousandRandomGrasps) {
  constexpr int kTrials = 10000;
  std::mt19937 random(20261214);
  int comparisons = 0, linf = 0, closures = 0, fallbacks = 0, graspit_off = 0;
  int graspit_verdicts = 0, graspit_checked = 0;
  double largest = 0, graspit_largest = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const int count = ContactCount(random);
    const auto shape = testing::RandomGraspOfRandomShape(random, count);
    const auto wrenches = CalcGraspWrenches(shape.grasp, shape.cone_edges);
    std::vector<WrenchSpaceNorm> norms{WrenchSpaceNorm::kL1};
    // Π(m + 1) points: at most 81 for two contacts, 216 for three with m ≤ 5; qhull needs ~30 ms
    // for the 343–729 points of three contacts with more edges, too much for thousands.
    if (count == 2 || (count == 3 && shape.cone_edges <= 5))
      norms.push_back(WrenchSpaceNorm::kLinf);
    for (WrenchSpaceNorm norm : norms) {
      SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(count) + " contacts, " +
                   std::to_string(shape.cone_edges) + " edges, " + ToString(norm));
      ++comparisons;
      if (norm == WrenchSpaceNorm::kLinf) ++linf;
      EpsilonSearchOptions search_options;
      search_options.norm = norm;
      const EpsilonSearch search = SearchEpsilon(wrenches, search_options);
      if (!search.completed) {
        ++fallbacks;
        ADD_FAILURE() << "the search gave up: " << search.problem;
        continue;
      }
      const QhullEpsilon reference = QhullQuality(wrenches, norm, kExactQhullOptions);
      ASSERT_EQ(search.force_closure, reference.force_closure)
          << "search [" << search.lower_bound << ", " << search.upper_bound << "] "
          << search.problem << "; qhull " << reference.nearest;
      if (!reference.force_closure) {
        EXPECT_EQ(search.epsilon, -1);
        continue;
      }
      ++closures;
      // The certificate, recomputed here: h along the worst normal is the upper bound and the
      // bounds meet.
      EXPECT_NEAR(SupportValue(wrenches, norm, search.worst_wrench), search.upper_bound, 1e-14);
      EXPECT_LE(search.upper_bound - search.lower_bound, 1e-11);
      EXPECT_GE(search.upper_bound - search.lower_bound, -1e-14);
      EXPECT_NEAR(search.worst_wrench.norm(), 1, 1e-12);
      const double difference = std::abs(search.epsilon - reference.epsilon) / reference.epsilon;
      largest = std::max(largest, difference);
      EXPECT_LE(difference, 1e-6) << search.epsilon << " vs " << reference.epsilon;

      // GraspIt!'s options, on every fifth grasp (qhull is most of the run time): where they
      // differ, the support function says which value is right.
      if (trial % 5 != 0) continue;
      ++graspit_checked;
      const QhullEpsilon graspit = QhullQuality(wrenches, norm, internal::kQhullOptions);
      const double graspit_difference = (graspit.nearest - search.epsilon) / search.epsilon;
      graspit_largest = std::max(graspit_largest, std::abs(graspit_difference));
      if (std::abs(graspit_difference) <= 1e-6) continue;
      ++graspit_off;
      if (graspit_difference > 0) {
        // Too large: a direction the grasp resists less, h(worst) = ε < qhull's ε, exists.
        EXPECT_LT(search.upper_bound, graspit.nearest);
      } else {
        // Too small (even to "not force closure"): its hyperplane is no supporting one, wrenches
        // lie beyond it.
        EXPECT_GT(SupportValue(wrenches, norm, graspit.normal),
                  graspit.nearest + 1e-6 * search.epsilon);
        if (!graspit.force_closure) ++graspit_verdicts;
      }
    }
  }
  std::printf(
      "%d comparisons (%d L-infinity), %d force closure, %d search fallbacks, largest relative "
      "difference %.3g; GraspIt!'s qhull options off by more than 1e-6 in %d of %d (largest %.3g, "
      "%d of "
      "them \"not "
      "force closure\")\n",
      comparisons, linf, closures, fallbacks, largest, graspit_off, graspit_checked,
      graspit_largest, graspit_verdicts);
  EXPECT_EQ(fallbacks, 0);
  // The sample must exercise both verdicts and the L-infinity space.
  EXPECT_GT(closures, 3000);
  EXPECT_LT(closures, comparisons - 1000);
  EXPECT_GT(linf, 500);
}

}  // namespace
}  // namespace graspsim::grasp
