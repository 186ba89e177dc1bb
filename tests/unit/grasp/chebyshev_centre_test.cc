// The small LP behind the interior point of a wrench space slice, on shapes with a known centre
// (to 1e-9: Clp solves it to a tolerance of 1e-10).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "grasp/internal_chebyshev_centre.h"

namespace graspsim::grasp::internal {
namespace {

TEST(ChebyshevCentre, BoxAwayFromTheOrigin) {
  // [2, 4] × [−1, 1] × [10, 16]: the deepest points have depth 1 (the y extent limits it); x is
  // then pinned at 3, z anywhere in [11, 15].
  std::vector<HalfSpace3> box = {{{1, 0, 0}, -4},  {{-1, 0, 0}, 2},  {{0, 1, 0}, -1},
                                 {{0, -1, 0}, -1}, {{0, 0, 1}, -16}, {{0, 0, -1}, 10}};
  const ChebyshevCentre c = CalcChebyshevCentre(box, 100);
  EXPECT_NEAR(c.radius, 1, 1e-9);
  EXPECT_NEAR(c.centre.x(), 3, 1e-9);
  EXPECT_NEAR(c.centre.y(), 0, 1e-9);
  EXPECT_GE(c.centre.z(), 11 - 1e-9);
  EXPECT_LE(c.centre.z(), 15 + 1e-9);
}

TEST(ChebyshevCentre, SimplexCorner) {
  // x, y, z ≥ 0 and x + y + z ≤ 1: the in-centre of this tetrahedron is at r(1, 1, 1) with
  // r = 1 / (3 + √3).
  const double s = 1 / std::sqrt(3.0);
  std::vector<HalfSpace3> tetra = {
      {{-1, 0, 0}, 0}, {{0, -1, 0}, 0}, {{0, 0, -1}, 0}, {{s, s, s}, -s}};
  const ChebyshevCentre c = CalcChebyshevCentre(tetra, 10);
  const double r = 1 / (3 + std::sqrt(3.0));
  EXPECT_NEAR(c.radius, r, 1e-9);
  EXPECT_NEAR((c.centre - Eigen::Vector3d::Constant(r)).norm(), 0, 1e-9);
}

TEST(ChebyshevCentre, DisjointAndFlat) {
  // x ≥ 1 and x ≤ −1: the point x = 0 violates both least, by 1.
  const ChebyshevCentre disjoint = CalcChebyshevCentre({{{-1, 0, 0}, 1}, {{1, 0, 0}, 1}}, 10);
  EXPECT_NEAR(disjoint.radius, -1, 1e-9);
  // x ≥ 1 and x ≤ 1: a plane.
  const ChebyshevCentre flat = CalcChebyshevCentre({{{-1, 0, 0}, 1}, {{1, 0, 0}, -1}}, 10);
  EXPECT_NEAR(flat.radius, 0, 1e-9);
  EXPECT_NEAR(flat.centre.x(), 1, 1e-9);
  // Nothing but the box: its centre, depth = the bound.
  const ChebyshevCentre free = CalcChebyshevCentre({}, 5);
  EXPECT_NEAR(free.radius, 5, 1e-9);
}

}  // namespace
}  // namespace graspsim::grasp::internal
