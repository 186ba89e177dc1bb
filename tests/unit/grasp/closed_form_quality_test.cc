// Grasps whose ε follows from geometry worked out here, not from the code under test.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "closed_form_grasps.h"
#include "graspsim/grasp/grasp_quality.h"

namespace graspsim::grasp {
namespace {

using testing::BruteForceInradius;
using testing::OffCentreCubeGrasp;
using testing::ThreeFingerSphereGrasp;

// qhull merges only facets coplanar to rounding (no C-0.0001): its hyperplanes are exact to
// rounding, far inside this.
constexpr double kHullTolerance = 1e-9;

TEST(ClosedFormQuality, FrictionlessCubeWithOffCentreContacts) {
  // Contact (σ, τ) on axis i pushes −σ e_i with torque (σe_i + τe_(i+1)) × (−σe_i) / r
  // = στ e_(i+2) / r. So the 12 wrenches lie in three orthogonal planes (f_i, t_(i+2)), four in
  // each at (±1, ±k) with k = s / r: a rectangle R = [−1, 1] × [−k, k] per plane, and the
  // space is the free sum R ⊕ R ⊕ R. Its facets are dual to the vertices of the product of the
  // polar diamonds (vertices (±1, 0), (0, ±1/k)): hyperplanes u·w = 1 with u = (u1, u2, u3), each
  // u_j a diamond vertex, at distance 1/|u|. For k < 1 the nearest takes (0, ±1/k) in every
  // plane: ε = k/√3. The volume of a free sum of three 2-D bodies is Π(2!·area)/6!.
  const double s = 0.5;
  const double k = s / std::sqrt(3.0);
  const double expected_epsilon = k / std::sqrt(3.0);  // = s/3
  const double expected_volume = std::pow(2 * 4 * k, 3) / 720;
  GraspQualityOptions options;
  options.space.volume = true;
  const GraspQuality quality = EvaluateGrasp(OffCentreCubeGrasp(s), options);
  EXPECT_TRUE(quality.force_closure);
  EXPECT_NEAR(quality.epsilon, expected_epsilon, kHullTolerance);
  ASSERT_TRUE(quality.volume);
  EXPECT_NEAR(*quality.volume, expected_volume, 1e-3 * expected_volume);
  EXPECT_EQ(quality.points, 12);
  // The worst direction is pure torque, ±1/√3 on each torque axis.
  EXPECT_NEAR(quality.worst_wrench.norm(), 1, 1e-9);
  EXPECT_NEAR(quality.worst_wrench.head<3>().norm(), 0, kHullTolerance);
  for (int i = 3; i < 6; ++i)
    EXPECT_NEAR(std::abs(quality.worst_wrench[i]), 1 / std::sqrt(3.0), kHullTolerance);
}

TEST(ClosedFormQuality, CubeContactsAtTheFaceCentresResistNoTorque) {
  // s = 0: every torque is zero, the wrenches span only the three force dimensions.
  const GraspQuality quality = EvaluateGrasp(OffCentreCubeGrasp(0));
  EXPECT_FALSE(quality.force_closure);
  EXPECT_EQ(quality.epsilon, -1);
}

TEST(ClosedFormQuality, SymmetricThreeFingerGraspOfASphere) {
  // With p_j on the equator and n_j = −p_j, p × n = 0, and an edge n + µ(a e_z + b t_j)
  // (t_j the equator tangent, a = cos θ or sin θ per the §5.3 frame) has torque
  // µ(−a t_j + b e_z). In the coordinates (f_z, τ_x, τ_y) contact j spans only the segment
  // aµ(1, −t_j), |a| ≤ 1: the projection is the octahedron of ±µ(1, −t_j). Its facet through
  // µ(1, −t1), µ(1, −t2), −µ(1, −t3) is u·w = 1 with u = (1/3, (4/3)t3)/µ, at distance
  // 3µ/√17 — nearer than the facet f_z = µ. So ε ≤ 3µ/√17 whatever the rest does.
  for (double mu : {0.3, 0.5, 1.0}) {
    SCOPED_TRACE(mu);
    const GraspContacts grasp = ThreeFingerSphereGrasp(mu);
    GraspQualityOptions options;
    options.cone_edges = 6;  // θ = 0 is an edge, so |a| = 1 is reached; 18 points
    const GraspQuality quality = EvaluateGrasp(grasp, options);
    ASSERT_TRUE(quality.force_closure);
    EXPECT_LE(quality.epsilon, 3 * mu / std::sqrt(17.0) + kHullTolerance);
    std::vector<Wrench> points;
    for (const auto& contact : CalcGraspWrenches(grasp, options.cone_edges))
      points.insert(points.end(), contact.begin(), contact.end());
    EXPECT_NEAR(quality.epsilon, BruteForceInradius(points), kHullTolerance);
  }
}

}  // namespace
}  // namespace graspsim::grasp
