// 3-D slices of wrench spaces whose shape is known in closed form, and invariants of the slice
// of a real grasp.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "closed_form_grasps.h"
#include "graspsim/common/error.h"
#include "graspsim/grasp/grasp_quality.h"
#include "graspsim/grasp/wrench_projection.h"

namespace graspsim::grasp {
namespace {

/// The L1 space of these points is their convex hull.
WrenchSpace HullOf(const std::vector<Wrench>& points) {
  return BuildWrenchSpace({ContactWrenches(points)}, {});
}

/// ‖w‖₁ ≤ 1: the hull of ±e_i.
WrenchSpace CrossPolytope() {
  std::vector<Wrench> points;
  for (int i = 0; i < 6; ++i)
    for (double s : {1.0, -1.0}) points.push_back(s * Wrench::Unit(i));
  return HullOf(points);
}

/// The box [lo, hi]^6 with lo, hi per coordinate.
WrenchSpace Box(const Wrench& lo, const Wrench& hi) {
  std::vector<Wrench> points;
  for (int corner = 0; corner < 64; ++corner) {
    Wrench w;
    for (int k = 0; k < 6; ++k) w[k] = (corner >> k & 1) ? hi[k] : lo[k];
    points.push_back(w);
  }
  return HullOf(points);
}

/// Checks what any drawable polytope must satisfy: every face is planar, its vertices run
/// counter-clockwise about its outward normal, every vertex is on the inner side of every face,
/// and every vertex belongs to at least three faces.
void ExpectWellFormed(const WrenchProjection& p) {
  ASSERT_FALSE(p.empty()) << p.problem;
  std::vector<int> uses(p.vertices.size(), 0);
  for (const ProjectionFace& face : p.faces) {
    ASSERT_GE(face.vertices.size(), 3u);
    EXPECT_NEAR(face.normal.norm(), 1, 1e-12);
    const double plane = face.normal.dot(p.vertices[face.vertices[0]]);
    for (std::size_t k = 0; k < face.vertices.size(); ++k) {
      const Eigen::Vector3d& a = p.vertices[face.vertices[k]];
      const Eigen::Vector3d& b = p.vertices[face.vertices[(k + 1) % face.vertices.size()]];
      const Eigen::Vector3d& c = p.vertices[face.vertices[(k + 2) % face.vertices.size()]];
      EXPECT_NEAR(face.normal.dot(a), plane, 1e-9);
      EXPECT_GT((b - a).cross(c - b).dot(face.normal), -1e-12) << "not counter-clockwise";
      ++uses[face.vertices[k]];
    }
    for (const Eigen::Vector3d& v : p.vertices) EXPECT_LE(face.normal.dot(v), plane + 1e-9);
  }
  for (int n : uses) EXPECT_GE(n, 3);
}

/// Whether the projection's vertices are exactly `expected`, in any order.
void ExpectVertices(const WrenchProjection& p, const std::vector<Eigen::Vector3d>& expected) {
  ASSERT_EQ(p.vertices.size(), expected.size()) << p.problem;
  for (const Eigen::Vector3d& e : expected)
    EXPECT_TRUE(std::any_of(p.vertices.begin(), p.vertices.end(),
                            [&](const Eigen::Vector3d& v) { return (v - e).norm() < 1e-9; }))
        << "missing vertex " << e.transpose();
}

std::vector<Eigen::Vector3d> Octahedron(double radius, const Eigen::Vector3d& centre) {
  std::vector<Eigen::Vector3d> vertices;
  for (int i = 0; i < 3; ++i)
    for (double s : {radius, -radius}) vertices.push_back(centre + s * Eigen::Vector3d::Unit(i));
  return vertices;
}

TEST(WrenchProjection, CrossPolytopeAtZeroTorqueIsTheUnitOctahedron) {
  const WrenchProjection p = ProjectWrenchSpace(CrossPolytope(), ForceSpaceSlice());
  EXPECT_EQ(p.free_axes, (std::array<int, 3>{0, 1, 2}));
  ExpectWellFormed(p);
  ExpectVertices(p, Octahedron(1, Eigen::Vector3d::Zero()));
  ASSERT_EQ(p.faces.size(), 8u);
  for (const ProjectionFace& face : p.faces) {
    EXPECT_EQ(face.vertices.size(), 3u);
    // The faces of ‖x‖₁ ≤ 1 have normals (±1, ±1, ±1)/√3.
    EXPECT_NEAR(face.normal.cwiseAbs().minCoeff(), 1 / std::sqrt(3.0), 1e-12);
  }
}

TEST(WrenchProjection, CrossPolytopeAtFixedTorqueShrinksByItsL1Norm) {
  // ‖f‖₁ ≤ 1 − ‖c‖₁ when the torques are fixed at c.
  const Eigen::Vector3d c(0.1, -0.2, 0.15);
  const WrenchProjection p = ProjectWrenchSpace(CrossPolytope(), ForceSpaceSlice(c));
  ExpectWellFormed(p);
  ExpectVertices(p, Octahedron(0.55, Eigen::Vector3d::Zero()));
  // The same in torque space with forces fixed.
  const WrenchProjection q = ProjectWrenchSpace(CrossPolytope(), TorqueSpaceSlice(c));
  EXPECT_EQ(q.free_axes, (std::array<int, 3>{3, 4, 5}));
  ExpectVertices(q, Octahedron(0.55, Eigen::Vector3d::Zero()));
}

TEST(WrenchProjection, MixedFreeAxes) {
  // Free fx, ty, tz; fy = 0.3 and fz = tx = 0: radius 0.7 in those three.
  const WrenchSlice slice = {std::nullopt, 0.3, 0.0, 0.0, std::nullopt, std::nullopt};
  const WrenchProjection p = ProjectWrenchSpace(CrossPolytope(), slice);
  EXPECT_EQ(p.free_axes, (std::array<int, 3>{0, 4, 5}));
  ExpectWellFormed(p);
  ExpectVertices(p, Octahedron(0.7, Eigen::Vector3d::Zero()));
}

TEST(WrenchProjection, BoxGivesABoxEvenAwayFromTheOrigin) {
  // The box does not contain the origin, so the interior point is the Chebyshev centre.
  Wrench lo, hi;
  lo << 0.5, -1, 2, -1, -1, -1;
  hi << 1.5, 1, 2.5, 1, 1, 1;
  const WrenchProjection p = ProjectWrenchSpace(Box(lo, hi), ForceSpaceSlice());
  ExpectWellFormed(p);
  std::vector<Eigen::Vector3d> corners;
  for (int corner = 0; corner < 8; ++corner)
    corners.emplace_back((corner & 1) ? 1.5 : 0.5, (corner & 2) ? 1 : -1, (corner & 4) ? 2.5 : 2);
  ExpectVertices(p, corners);
  EXPECT_EQ(p.faces.size(), 6u);
  for (const ProjectionFace& face : p.faces) EXPECT_EQ(face.vertices.size(), 4u);
}

TEST(WrenchProjection, SliceOutsideOrTouchingIsEmptyWithAReason) {
  const WrenchProjection outside =
      ProjectWrenchSpace(CrossPolytope(), ForceSpaceSlice(Eigen::Vector3d(0.5, 0.5, 0.5)));
  EXPECT_TRUE(outside.empty());
  EXPECT_NE(outside.problem.find("misses"), std::string::npos) << outside.problem;
  // ‖c‖₁ = 1: the slice is the single point f = 0.
  const WrenchProjection touching =
      ProjectWrenchSpace(CrossPolytope(), ForceSpaceSlice(Eigen::Vector3d(0.5, 0.25, -0.25)));
  EXPECT_TRUE(touching.empty());
  EXPECT_NE(touching.problem.find("flat"), std::string::npos) << touching.problem;
  // A box fixed outside its range in a coordinate whose facets have no free part.
  const WrenchProjection beside = ProjectWrenchSpace(Box(-Wrench::Ones(), Wrench::Ones()),
                                                     ForceSpaceSlice(Eigen::Vector3d(0, 0, 1.5)));
  EXPECT_TRUE(beside.empty());
  EXPECT_FALSE(beside.problem.empty());
}

TEST(WrenchProjection, NoHullGivesNoProjection) {
  const WrenchProjection p =
      ProjectWrenchSpace(HullOf({Wrench::Unit(0), -Wrench::Unit(0)}), ForceSpaceSlice());
  EXPECT_TRUE(p.empty());
  EXPECT_NE(p.problem.find("no wrench space hull"), std::string::npos) << p.problem;
}

TEST(WrenchProjection, RejectsSlicesThatDoNotFixThreeCoordinates) {
  const WrenchSpace space = CrossPolytope();
  WrenchSlice two = ForceSpaceSlice();
  two[5].reset();
  EXPECT_THROW(ProjectWrenchSpace(space, two), InputError);
  WrenchSlice four = ForceSpaceSlice();
  four[0] = 0.0;
  EXPECT_THROW(ProjectWrenchSpace(space, four), InputError);
  WrenchSlice nan = ForceSpaceSlice();
  nan[3] = std::nan("");
  EXPECT_THROW(ProjectWrenchSpace(space, nan), InputError);
}

TEST(WrenchProjection, ForceSpaceOfARealGraspLiftsIntoTheHull) {
  const WrenchSpace space =
      BuildWrenchSpace(CalcGraspWrenches(testing::CubeFaceCentreGrasp(0.5), 8), {});
  ASSERT_TRUE(CalcGraspQuality(space).force_closure);
  for (const WrenchSlice& slice : {ForceSpaceSlice(), TorqueSpaceSlice()}) {
    const WrenchProjection p = ProjectWrenchSpace(space, slice);
    ExpectWellFormed(p);
    for (const Eigen::Vector3d& v : p.vertices) {
      Wrench lifted;
      for (int axis = 0, free = 0; axis < 6; ++axis)
        lifted[axis] = slice[axis] ? *slice[axis] : v[free++];
      // Inside the 6-D space and on its boundary: some facet is active at every vertex.
      EXPECT_TRUE(space.Contains(lifted, 1e-9));
      double closest = std::numeric_limits<double>::infinity();
      for (const WrenchSpaceFacet& f : space.facets)
        closest = std::min(closest, std::abs(f.normal.dot(lifted) + f.offset));
      EXPECT_LT(closest, 1e-9);
    }
  }
  // Pure normal pushes are the points of the space with zero torque: the unit force along each
  // contact normal (at the face centres r × n = 0) is in the force slice.
  const WrenchProjection forces = ProjectWrenchSpace(space, ForceSpaceSlice());
  for (const ProjectionFace& face : forces.faces)
    for (int i = 0; i < 3; ++i)
      for (double s : {1.0, -1.0})
        EXPECT_LE(face.normal.dot(s * Eigen::Vector3d::Unit(i)),
                  face.normal.dot(forces.vertices[face.vertices[0]]) + 1e-9);
}

}  // namespace
}  // namespace graspsim::grasp
