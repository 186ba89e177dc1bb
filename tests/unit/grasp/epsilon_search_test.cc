// The support search on its own: closed-form grasps, degenerate and boundary inputs, L∞ from the
// support function against L∞ from qhull, threads, and EvaluateGrasp's choice of method.
#include <cmath>
#include <limits>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "closed_form_grasps.h"
#include "grasp/internal_convex_hull.h"
#include "graspsim/grasp/epsilon_search.h"
#include "graspsim/grasp/grasp_quality.h"
#include "random_grasps.h"

namespace graspsim::grasp {
namespace {

using math::Vector3;

EpsilonSearch Search(const std::vector<ContactWrenches>& wrenches,
                     WrenchSpaceNorm norm = WrenchSpaceNorm::kL1) {
  EpsilonSearchOptions options;
  options.norm = norm;
  return SearchEpsilon(wrenches, options);
}

EpsilonSearch Search(const GraspContacts& grasp, WrenchSpaceNorm norm = WrenchSpaceNorm::kL1,
                     int cone_edges = 8) {
  return Search(CalcGraspWrenches(grasp, cone_edges), norm);
}

/// ε of an unmerged qhull hull (no C-0.0001), −1 without force closure.
double ExactQhullEpsilon(const std::vector<ContactWrenches>& wrenches, WrenchSpaceNorm norm) {
  WrenchSpaceOptions options;
  options.norm = norm;
  WrenchSpace space;
  space.points = WrenchSpacePoints(wrenches, options);
  space.facets = internal::CalcConvexHull6(space.points, false, "Qx Q12").facets;
  return CalcGraspQuality(space).epsilon;
}

void ExpectNotForceClosure(const EpsilonSearch& search) {
  EXPECT_TRUE(search.completed) << search.problem;
  EXPECT_FALSE(search.force_closure);
  EXPECT_EQ(search.epsilon, -1);
}

TEST(EpsilonSearch, FrictionlessCubeWithOffCentreContacts) {
  // closed_form_quality_test.cc: ε = s/3, the worst direction pure torque ±1/√3 on each axis.
  for (double s : {0.2, 0.5, 0.9}) {
    SCOPED_TRACE(s);
    const EpsilonSearch search = Search(testing::OffCentreCubeGrasp(s));
    ASSERT_TRUE(search.completed) << search.problem;
    ASSERT_TRUE(search.force_closure);
    EXPECT_NEAR(search.epsilon, s / 3, 1e-12);
    EXPECT_LE(search.lower_bound, search.upper_bound + 1e-15);
    EXPECT_LE(search.upper_bound - search.lower_bound, 1e-12);
    EXPECT_NEAR(search.worst_wrench.head<3>().norm(), 0, 1e-12);
    for (int i = 3; i < 6; ++i)
      EXPECT_NEAR(std::abs(search.worst_wrench[i]), 1 / std::sqrt(3.0), 1e-12);
  }
}

TEST(EpsilonSearch, ThreeFingerSphereGraspMatchesTheBruteForceInradius) {
  for (double mu : {0.3, 0.5, 1.0}) {
    SCOPED_TRACE(mu);
    const auto wrenches = CalcGraspWrenches(testing::ThreeFingerSphereGrasp(mu), 6);
    std::vector<Wrench> points;
    for (const auto& contact : wrenches)
      points.insert(points.end(), contact.begin(), contact.end());
    const EpsilonSearch search = Search(wrenches);
    ASSERT_TRUE(search.force_closure);
    EXPECT_NEAR(search.epsilon, testing::BruteForceInradius(points), 1e-9);
    EXPECT_LE(search.epsilon, 3 * mu / std::sqrt(17.0));
  }
}

TEST(EpsilonSearch, NoneToSixFrictionlessContacts) {
  std::mt19937 random(3);
  for (int count = 0; count <= 6; ++count) {
    SCOPED_TRACE(count);
    const GraspContacts grasp = testing::RandomSphereGrasp(random, count, 0);
    ExpectNotForceClosure(Search(grasp, WrenchSpaceNorm::kL1));
    // L∞: a parallelotope with a corner at the origin, or flat.
    ExpectNotForceClosure(Search(grasp, WrenchSpaceNorm::kLinf));
  }
  EXPECT_EQ(Search(GraspContacts{}).problem, "no contacts");
}

TEST(EpsilonSearch, FlatSetsSayHowFlat) {
  // Contacts around a circle in z = 0 with in-plane normals: forces in the plane, torques about
  // z only.
  const GraspContacts grasp = testing::CoplanarCircleGrasp();
  for (WrenchSpaceNorm norm : {WrenchSpaceNorm::kL1, WrenchSpaceNorm::kLinf}) {
    const EpsilonSearch search = Search(grasp, norm);
    ExpectNotForceClosure(search);
    // L1: the twelve points [n; τz] lie in a 2-D affine plane; L∞ adds the origin.
    EXPECT_EQ(search.problem, std::string("the contact wrenches span only ") +
                                  (norm == WrenchSpaceNorm::kL1 ? "2" : "3") +
                                  " of the 6 wrench dimensions");
  }
}

TEST(EpsilonSearch, ParallelNormalsAndRepeatedContacts) {
  std::mt19937 random(5);
  for (double mu : {0.0, 0.5}) {
    const GraspContacts grasp = testing::ParallelNormalsGrasp(random, mu);
    ExpectNotForceClosure(Search(grasp));
    ExpectNotForceClosure(Search(grasp, WrenchSpaceNorm::kLinf));
  }
  const GraspContacts repeated = testing::RepeatedContactGrasp();
  ExpectNotForceClosure(Search(repeated));
  ExpectNotForceClosure(Search(repeated, WrenchSpaceNorm::kLinf));
}

TEST(EpsilonSearch, RepeatedWrenchesOfAForceClosureGrasp) {
  // Every contact twice: the same space, the same ε, no trouble with coincident points.
  const GraspContacts once = testing::OffCentreCubeGrasp(0.5);
  GraspContacts twice = once;
  twice.contacts.insert(twice.contacts.end(), once.contacts.begin(), once.contacts.end());
  EXPECT_NEAR(Search(twice).epsilon, 0.5 / 3, 1e-12);
}

TEST(EpsilonSearch, TwoContactsNeverCloseEvenInLinf) {
  // No wrench of two point contacts has a torque about the line through them: the space is
  // exactly 5-D, whatever the friction (qhull's path used to call such a set 6-D by rounding).
  std::mt19937 random(319);
  for (int trial = 0; trial < 50; ++trial) {
    const GraspContacts grasp = testing::RandomSphereGrasp(random, 2, 1.0, 0.3);
    ExpectNotForceClosure(Search(grasp, WrenchSpaceNorm::kL1));
    ExpectNotForceClosure(Search(grasp, WrenchSpaceNorm::kLinf));
    GraspQualityOptions options;
    options.space.norm = WrenchSpaceNorm::kLinf;
    options.space.volume = true;
    EXPECT_FALSE(EvaluateGrasp(grasp, options).force_closure);
  }
}

/// The cross-polytope of ±e1…±e5 in the plane w6 = 0 with apexes `top` e6 and `bottom` e6.
std::vector<ContactWrenches> DoublePyramid(double top, std::optional<double> bottom) {
  ContactWrenches points;
  for (int i = 0; i < 5; ++i) {
    points.push_back(Wrench::Unit(i));
    points.push_back(-Wrench::Unit(i));
  }
  points.push_back(top * Wrench::Unit(5));
  if (bottom) points.push_back(*bottom * Wrench::Unit(5));
  return {points};
}

TEST(EpsilonSearch, OriginExactlyOnTheBoundary) {
  // The origin lies in the base facet w6 = 0 of a full-dimensional pyramid.
  const EpsilonSearch search = Search(DoublePyramid(1, std::nullopt));
  ExpectNotForceClosure(search);
  EXPECT_LE(search.upper_bound, 1e-10);
  EXPECT_NEAR(search.worst_wrench[5], -1, 1e-12);
}

TEST(EpsilonSearch, OriginJustInside) {
  // A second apex at −δ e6: the nearest facets are σ·w − w6/δ = 1, at 1/√(5 + 1/δ²).
  for (double delta : {1e-3, 1e-6, 1e-9}) {
    SCOPED_TRACE(delta);
    const EpsilonSearch search = Search(DoublePyramid(1, -delta));
    ASSERT_TRUE(search.force_closure);
    EXPECT_NEAR(search.epsilon, 1 / std::sqrt(5 + 1 / (delta * delta)), 1e-12 * 1);
  }
  // Below the 1e-10 threshold the origin counts as on the boundary.
  ExpectNotForceClosure(Search(DoublePyramid(1, -1e-11)));
}

TEST(EpsilonSearch, LinfFromTheSupportFunctionEqualsLinfFromQhull) {
  std::mt19937 random(17);
  int closures = 0;
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE(trial);
    const int contacts = 3;  // at most 7³ points: qhull stays quick
    const auto wrenches =
        CalcGraspWrenches(testing::RandomSphereGrasp(random, contacts, 0.6), 4 + trial % 3);
    const EpsilonSearch search = Search(wrenches, WrenchSpaceNorm::kLinf);
    ASSERT_TRUE(search.completed) << search.problem;
    const double reference = ExactQhullEpsilon(wrenches, WrenchSpaceNorm::kLinf);
    EXPECT_EQ(search.force_closure, reference > 0);
    if (!search.force_closure) continue;
    ++closures;
    EXPECT_NEAR(search.epsilon, reference, 1e-9 * reference);
    // GraspIt!'s merged hull is within its merge tolerance.
    WrenchSpaceOptions options;
    options.norm = WrenchSpaceNorm::kLinf;
    EXPECT_NEAR(search.epsilon, CalcGraspQuality(BuildWrenchSpace(wrenches, options)).epsilon,
                2e-4);
  }
  EXPECT_GT(closures, 5);
}

TEST(EpsilonSearch, LinfNeedsNoPointList) {
  // 9^12 points would be refused by the hull path; the support function needs none. The L∞
  // space holds the L1 space, so its ε is at least as large.
  std::mt19937 random(23);
  int closures = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const auto wrenches = CalcGraspWrenches(testing::RandomSphereGrasp(random, 12, 0.5), 8);
    const EpsilonSearch l1 = Search(wrenches, WrenchSpaceNorm::kL1);
    const EpsilonSearch linf = Search(wrenches, WrenchSpaceNorm::kLinf);
    ASSERT_TRUE(linf.completed) << linf.problem;
    if (!l1.force_closure) continue;
    ++closures;
    EXPECT_TRUE(linf.force_closure);
    EXPECT_GE(linf.epsilon, l1.epsilon);
  }
  EXPECT_GT(closures, 5);
}

TEST(EpsilonSearch, ThreadsGetTheSameResultsAsOneThread) {
  std::mt19937 random(29);
  std::vector<std::vector<ContactWrenches>> grasps;
  for (int i = 0; i < 40; ++i)
    grasps.push_back(CalcGraspWrenches(testing::RandomSphereGrasp(random, 4 + i % 9, 0.5), 8));
  std::vector<double> expected;
  for (const auto& wrenches : grasps) expected.push_back(Search(wrenches).epsilon);
  std::vector<std::vector<double>> per_thread(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (const auto& wrenches : grasps) per_thread[t].push_back(Search(wrenches).epsilon);
    });
  for (auto& thread : threads) thread.join();
  for (const auto& results : per_thread) EXPECT_EQ(results, expected);
}

TEST(EpsilonSearch, TheIterationCapLeavesTheSearchIncomplete) {
  // The caller (EvaluateGrasp) then builds the hull; with the default cap it never happens.
  const auto wrenches = CalcGraspWrenches(testing::ThreeFingerSphereGrasp(0.5), 8);
  EpsilonSearchOptions options;
  options.max_iterations = 2;
  const EpsilonSearch capped = SearchEpsilon(wrenches, options);
  EXPECT_FALSE(capped.completed);
  EXPECT_EQ(capped.problem, "the iteration cap of 2 support points was reached");
  const EpsilonSearch full = SearchEpsilon(wrenches);
  EXPECT_TRUE(full.completed);
  EXPECT_GT(full.iterations, 2);
}

TEST(EpsilonSearch, EvaluateGraspSearchesUnlessTheVolumeIsAsked) {
  const GraspContacts grasp = testing::OffCentreCubeGrasp(0.5);
  GraspQualityOptions options;
  const GraspQuality fast = EvaluateGrasp(grasp, options);
  EXPECT_EQ(fast.method, "search");
  EXPECT_FALSE(fast.volume);
  ASSERT_TRUE(fast.epsilon_upper_bound);
  EXPECT_NEAR(fast.epsilon, 0.5 / 3, 1e-12);
  EXPECT_GE(*fast.epsilon_upper_bound, fast.epsilon);
  options.space.volume = true;
  const GraspQuality hull = EvaluateGrasp(grasp, options);
  EXPECT_EQ(hull.method, "qhull");
  EXPECT_TRUE(hull.volume);
  EXPECT_FALSE(hull.epsilon_upper_bound);
  EXPECT_NEAR(hull.epsilon, fast.epsilon, 2e-4);
  // Eight facets are equally near (±1/√3 on each torque axis): either may pick any of them.
  EXPECT_NEAR(hull.worst_wrench.head<3>().norm(), 0, 2e-4);
  EXPECT_NEAR(fast.worst_wrench.head<3>().norm(), 0, 1e-12);
}

}  // namespace
}  // namespace graspsim::grasp
