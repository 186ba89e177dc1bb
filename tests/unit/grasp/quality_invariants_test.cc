// Properties every grasp wrench space has, checked on seeded random grasps of a sphere.
#include <random>

#include <gtest/gtest.h>

#include "graspsim/grasp/grasp_quality.h"
#include "random_grasps.h"

namespace graspsim::grasp {
namespace {

// qhull merges only facets coplanar to rounding (no C-0.0001): its hyperplanes are exact to
// rounding, far inside this.
constexpr double kHullTolerance = 1e-9;

struct RandomGraspCase {
  GraspContacts grasp;
  std::vector<ContactWrenches> wrenches;
};

/// Random grasps with 4 to `max_contacts` contacts, µ in [0.3, 1], force closure or not.
std::vector<RandomGraspCase> RandomGrasps(int count, int cone_edges, int max_contacts = 6,
                                          double torque_scale = 1) {
  std::mt19937 random(20240605);
  std::uniform_int_distribution<int> contacts(4, max_contacts);
  std::uniform_real_distribution<double> mu(0.3, 1.0);
  std::vector<RandomGraspCase> cases;
  for (int i = 0; i < count; ++i) {
    RandomGraspCase entry;
    entry.grasp = testing::RandomSphereGrasp(random, contacts(random), mu(random));
    entry.grasp.max_radius *= torque_scale;
    entry.wrenches = CalcGraspWrenches(entry.grasp, cone_edges);
    cases.push_back(std::move(entry));
  }
  return cases;
}

TEST(QualityInvariants, EveryContactWrenchIsInsideItsHullAndNoVertexIsNearerThanEpsilon) {
  int closures = 0;
  for (const auto& entry : RandomGrasps(20, 8)) {
    const WrenchSpace space = BuildWrenchSpace(entry.wrenches, {});
    ASSERT_FALSE(space.facets.empty()) << space.problem;
    for (const auto& contact : entry.wrenches)
      for (const auto& w : contact) EXPECT_TRUE(space.Contains(w, kHullTolerance));
    const GraspQuality quality = CalcGraspQuality(space);
    if (!quality.force_closure) continue;
    ++closures;
    ASSERT_FALSE(space.vertices.empty());
    for (std::size_t v : space.vertices)
      EXPECT_LE(quality.epsilon, space.points.at(v).norm() + kHullTolerance);
    // The worst wrench is a unit facet normal; ε is its facet's distance.
    EXPECT_NEAR(quality.worst_wrench.norm(), 1, 1e-9);
  }
  EXPECT_GT(closures, 5) << "too few force-closure grasps to test anything";
}

TEST(QualityInvariants, TheLinfSpaceHoldsTheL1Space) {
  int closures = 0;
  // 4 edges and 4 contacts: 5^4 L∞ points, 0.2 s a hull (5^5 take over a second). Torques over
  // twice the radius: qhull 8 gives up on one of those L∞ spaces with its merging options
  // ("wide merge"), which must then be hulled joggled.
  std::vector<RandomGraspCase> cases = RandomGrasps(10, 4, 5);
  for (auto& entry : RandomGrasps(10, 4, 5, 2)) cases.push_back(std::move(entry));
  for (const auto& entry : cases) {
    if (entry.grasp.contacts.size() > 4) continue;
    const WrenchSpace l1 = BuildWrenchSpace(entry.wrenches, {});
    WrenchSpaceOptions linf_options;
    linf_options.norm = WrenchSpaceNorm::kLinf;
    const WrenchSpace linf = BuildWrenchSpace(entry.wrenches, linf_options);
    ASSERT_FALSE(linf.facets.empty()) << linf.problem;
    for (const auto& w : l1.points) EXPECT_TRUE(linf.Contains(w, kHullTolerance));
    const GraspQuality q1 = CalcGraspQuality(l1);
    const GraspQuality qinf = CalcGraspQuality(linf);
    if (q1.force_closure) {
      ++closures;
      EXPECT_TRUE(qinf.force_closure);
      EXPECT_GE(qinf.epsilon, q1.epsilon - kHullTolerance);
    }
  }
  EXPECT_GT(closures, 5);
}

TEST(QualityInvariants, EpsilonGrowsWithFriction) {
  // A smaller cone's edges are convex combinations of the normal (the mean of the larger cone's
  // edges) and the larger cone's edges, so the L1 space can only grow with µ.
  std::mt19937 random(7);
  int checked = 0;
  for (int trial = 0; trial < 10; ++trial) {
    GraspContacts grasp = testing::RandomSphereGrasp(random, 5, 0.1);
    double previous = -1;
    for (double mu : {0.1, 0.2, 0.4, 0.6, 0.8, 1.0}) {
      for (auto& contact : grasp.contacts) contact.mu = mu;
      const double epsilon = EvaluateGrasp(grasp).epsilon;
      EXPECT_GE(epsilon, previous - kHullTolerance) << "µ " << mu << ", trial " << trial;
      if (epsilon > 0 && previous > 0) ++checked;
      previous = epsilon;
    }
  }
  EXPECT_GT(checked, 10);
}

}  // namespace
}  // namespace graspsim::grasp
