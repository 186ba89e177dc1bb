// Soft-finger contacts (reference §5.6): the friction ellipsoid sampling, what torsion adds to
// a grasp, the paraboloid fit on meshes of known curvature and the mattress model against
// numbers worked out by hand.
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "graspsim/common/error.h"
#include "graspsim/geometry/primitive_meshes.h"
#include "graspsim/grasp/friction_ellipsoid.h"
#include "graspsim/grasp/grasp_quality.h"
#include "graspsim/grasp/object_grasp.h"
#include "graspsim/grasp/soft_finger.h"

namespace graspsim::grasp {
namespace {

using math::Vector3;

TEST(FrictionEllipsoid, SoftFingerSamplingHasTwentyEdgesOnTheEllipsoid) {
  const Eigen::Vector3d e(1, 1, 0.3);
  const std::vector<Eigen::Vector3d> edges = SampleFrictionEllipsoid(SoftFingerLatitudes(), e);
  ASSERT_EQ(edges.size(), 20u);  // 1 + 5 + 8 + 5 + 1
  for (const Eigen::Vector3d& edge : edges) EXPECT_NEAR(edge.cwiseQuotient(e).norm(), 1, 1e-12);
  // The poles are pure torsion, the equator pure sliding friction.
  EXPECT_NEAR((edges.front() - Eigen::Vector3d(0, 0, 0.3)).norm(), 0, 1e-12);
  EXPECT_NEAR((edges.back() - Eigen::Vector3d(0, 0, -0.3)).norm(), 0, 1e-12);
  for (int k = 6; k < 14; ++k) EXPECT_NEAR(edges[k].z(), 0, 1e-12);
  EXPECT_THROW(SampleFrictionEllipsoid(SoftFingerLatitudes(), Eigen::Vector3d(1, 0, 1)),
               InputError);
}

TEST(SoftFinger, ContactWrenchesCarryTheTorsionAboutTheNormal) {
  GraspContact contact;
  contact.p_F = Vector3(0, 0, 2);
  contact.nhat_F = Vector3(0, 0, -1);
  contact.mu = 0.5;
  contact.torsion = 0.1;
  // With the torque origin at the contact, the torques are torsion only: ±0.1 about the normal
  // at the poles, scaled by the max radius 2.
  const ContactWrenches wrenches = CalcContactWrenches(contact, contact.p_F, 2, 8);
  ASSERT_EQ(wrenches.size(), 20u);
  double largest = 0;
  for (const Wrench& w : wrenches) {
    EXPECT_NEAR(w.tail<3>().cross(contact.nhat_F).norm(), 0, 1e-15);  // along the normal
    EXPECT_NEAR(w.head<3>().dot(contact.nhat_F), 1, 1e-12);           // unit normal force
    EXPECT_LE((w.head<3>() - contact.nhat_F).norm(), 0.5 + 1e-12);    // inside the µ disc
    largest = std::max(largest, w.tail<3>().norm());
  }
  EXPECT_NEAR(largest, 0.05, 1e-15);
  // A point contact of the same kind has none, and zero torsion is a point contact.
  contact.torsion = 0;
  for (const Wrench& w : CalcContactWrenches(contact, contact.p_F, 2, 8))
    EXPECT_EQ(w.tail<3>().norm(), 0);
}

TEST(SoftFinger, BadTorsionIsRejected) {
  GraspContacts grasp;
  grasp.contacts.resize(1);
  grasp.contacts[0].torsion = 0.01;  // but µ = 0
  EXPECT_THROW(CalcGraspWrenches(grasp, 8), InputError);
  grasp.contacts[0].mu = 0.5;
  grasp.contacts[0].torsion = -0.01;
  EXPECT_THROW(CalcGraspWrenches(grasp, 8), InputError);
  grasp.contacts[0].torsion = 0.01;
  EXPECT_EQ(CalcGraspWrenches(grasp, 8).at(0).size(), 20u);
}

/// Two frictional contacts at the ends of a diameter of the unit sphere.
GraspContacts AntipodalPinch(double torsion) {
  GraspContacts grasp;
  for (double s : {1.0, -1.0}) {
    GraspContact contact;
    contact.p_F = s * Vector3::UnitX();
    contact.nhat_F = -s * Vector3::UnitX();
    contact.mu = 0.5;
    contact.torsion = torsion;
    grasp.contacts.push_back(contact);
  }
  return grasp;
}

TEST(SoftFinger, TorsionLetsAnAntipodalPinchResistTwistAboutItsAxis) {
  // Point contacts on the x axis give no torque about x: the wrenches span 5 dimensions.
  const GraspQuality point = EvaluateGrasp(AntipodalPinch(0));
  EXPECT_FALSE(point.force_closure);
  EXPECT_EQ(point.facets, 0) << "an exactly flat set of wrenches has no hull";
  const GraspQuality soft = EvaluateGrasp(AntipodalPinch(0.05));
  EXPECT_TRUE(soft.force_closure) << soft.problem;
  EXPECT_GT(soft.epsilon, 0);
  // More torsion resists more: ε cannot drop, and here the twist limits it.
  const GraspQuality softer = EvaluateGrasp(AntipodalPinch(0.1));
  EXPECT_GT(softer.epsilon, soft.epsilon);
}

TEST(SoftFinger, ParaboloidFitRecoversASphereRadius) {
  const geometry::TriangleMesh sphere = geometry::MakeSphereMesh(0.05, 256, 128);
  // A contact on the equator, normal into the sphere, in a sphere turned and moved away.
  const math::RigidTransform X_WB = math::MakeRigidTransform(
      math::Quaternion(Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized())),
      Vector3(0.3, -0.2, 0.1));
  const Vector3 p_B = 0.05 * Vector3(std::cos(0.3), std::sin(0.3), 0);
  const Vector3 p_W = X_WB * p_B;
  const Vector3 nhat_W = X_WB.linear() * -p_B.normalized();
  const SurfaceCurvature k = FitSurfaceCurvature(sphere, X_WB, p_W, nhat_W, 3.5e-3);
  EXPECT_GE(k.points, 6);
  EXPECT_NEAR(1 / k.k_max, 0.05, 0.05 * 0.02);
  EXPECT_NEAR(1 / k.k_min, 0.05, 0.05 * 0.02);
}

TEST(SoftFinger, ParaboloidFitOfABoxFaceIsFlat) {
  const geometry::TriangleMesh box = geometry::MakeBoxMesh(Vector3(0.1, 0.08, 0.06));
  const SurfaceCurvature k =
      FitSurfaceCurvature(box, math::RigidTransform::Identity(), Vector3(0.05, 0.01, -0.005),
                          Vector3(-1, 0, 0), 3.5e-3);
  EXPECT_GT(k.points, 6);  // the corners are far: the face itself was sampled
  EXPECT_NEAR(k.k_max, 0, 1e-9);
  EXPECT_NEAR(k.k_min, 0, 1e-9);
}

TEST(SoftFinger, ParaboloidFitOfACylinderSide) {
  const geometry::TriangleMesh cylinder = geometry::MakeCylinderMesh(0.02, 0.1, 512);
  // Find the cylinder's axis: the mesh's longest extent.
  Eigen::Vector3d lo = cylinder.vertices[0], hi = cylinder.vertices[0];
  for (const auto& v : cylinder.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const Vector3 a = Vector3::Unit(axis), u = Vector3::Unit((axis + 1) % 3);
  const Vector3 centre = (lo + hi) / 2;
  const SurfaceCurvature k =
      FitSurfaceCurvature(cylinder, math::RigidTransform::Identity(), centre + 0.02 * u, -u, 4e-3);
  EXPECT_NEAR(k.k_max, 50, 50 * 0.02);
  EXPECT_NEAR(k.k_min, 0, 0.5);
  EXPECT_NEAR(std::abs(k.direction_W.dot(a)), 0, 1e-4);  // curved around the axis
}

TEST(SoftFinger, RelativeRadiiByJohnson) {
  SurfaceCurvature sphere;
  sphere.k_max = sphere.k_min = 1 / 0.05;
  SurfaceCurvature tip;
  tip.k_max = tip.k_min = 1 / 0.01;
  const SurfaceCurvature plane;
  // Two spheres: 1/R = 1/R1 + 1/R2 both ways.
  RelativeRadii r = CalcRelativeRadii(sphere, tip, 0.02);
  EXPECT_NEAR(r.r1, 1 / (20.0 + 100.0), 1e-15);
  EXPECT_NEAR(r.r2, 1 / (20.0 + 100.0), 1e-15);
  // Two parallel cylinders of radii 10 mm and 30 mm: 7.5 mm across, flat along → substitute.
  SurfaceCurvature c1, c2;
  c1.k_max = 100;
  c2.k_max = 1 / 0.03;
  c1.direction_W = c2.direction_W = Vector3::UnitY();
  r = CalcRelativeRadii(c1, c2, 0.02);
  EXPECT_NEAR(r.r1, 0.02, 1e-15);
  EXPECT_NEAR(r.r2, 0.0075, 1e-15);
  // Crossed at right angles, equal radii R: R' = R'' = R.
  c2.k_max = 100;
  c2.direction_W = Vector3::UnitX();
  r = CalcRelativeRadii(c1, c2, 0.02);
  EXPECT_NEAR(r.r1, 0.01, 1e-15);
  EXPECT_NEAR(r.r2, 0.01, 1e-15);
  // Flat on flat.
  r = CalcRelativeRadii(plane, plane, 0.02);
  EXPECT_EQ(r.r1, 0.02);
  EXPECT_EQ(r.r2, 0.02);
}

TEST(SoftFinger, MattressModelByHand) {
  // R' = R'' = 10 mm, E = 1.5e6 Pa, h = 3 mm, N = 5 N:
  // δ² = 5·0.003 / (1.5e6 · π · 0.01) = 0.015 / 47123.9 = 3.1831e-7 → δ = 0.56419 mm;
  // a = b = sqrt(2 · 0.56419e-3 · 0.01) = 3.3591 mm; limit/µ = 8 · 3.3591 / 15 = 1.7915 mm.
  MattressContact m = CalcMattressContact({0.01, 0.01}, 1.5e6, 5, 0.003);
  EXPECT_NEAR(m.depth, 0.56419e-3, 1e-8);
  EXPECT_NEAR(m.a, 3.3591e-3, 1e-7);
  EXPECT_NEAR(m.b, 3.3591e-3, 1e-7);
  EXPECT_NEAR(CalcTorsionLimit(1, m), 1.7915e-3, 1e-7);
  EXPECT_NEAR(CalcTorsionLimit(0.5, m), 0.5 * 1.7915e-3, 1e-7);
  // R' = 10 mm, R'' = 40 mm: √(R'R'') = 20 mm, δ = sqrt(1.5915e-7) = 0.39894 mm,
  // a = 2.8247 mm, b = 5.6494 mm, 8 sqrt(ab) / 15 = 2.1305 mm.
  m = CalcMattressContact({0.01, 0.04}, 1.5e6, 5, 0.003);
  EXPECT_NEAR(m.depth, 0.39894e-3, 1e-8);
  EXPECT_NEAR(m.a, 2.8247e-3, 1e-7);
  EXPECT_NEAR(m.b, 5.6494e-3, 1e-7);
  EXPECT_NEAR(CalcTorsionLimit(1, m), 2.1305e-3, 1e-7);
  // GraspIt!'s patch radius for rubber: 0.4 · (1.5e6)^−0.333 m ≈ 3.51 mm.
  EXPECT_NEAR(NeighbourhoodRadius(1.5e6), 3.511e-3, 1e-6);
  EXPECT_THROW(CalcMattressContact({0.01, 0.01}, 0, 5, 0.003), InputError);
  EXPECT_THROW(CalcMattressContact({0.01, 0.01}, 1.5e6, -1, 0.003), InputError);
}

multibody::BodyModel SphereBody(double radius, std::optional<double> youngs) {
  multibody::BodyModel body;
  body.name = "sphere";
  body.mesh = std::make_shared<geometry::TriangleMesh>(geometry::MakeSphereMesh(radius, 256, 128));
  body.mass_properties.max_radius = radius;
  body.youngs_modulus = youngs;
  return body;
}

TEST(SoftFinger, ObjectGraspFromMeshes) {
  // A 50 mm ball pinched on the x axis by two 10 mm fingertips of rubber (1.5e6 Pa).
  const multibody::BodyModel object = SphereBody(0.05, std::nullopt);
  const multibody::BodyModel tip = SphereBody(0.01, 1.5e6);
  std::vector<collision::Contact> contacts;
  std::vector<TouchingBody> fingers;
  for (double s : {1.0, -1.0}) {
    collision::Contact c;
    c.p_W = c.p_other_W = s * 0.05 * Vector3::UnitX();
    c.nhat_W = -s * Vector3::UnitX();
    c.X_WC = collision::CalcContactFrame(c.p_W, c.nhat_W, math::RigidTransform::Identity());
    c.mu_static = 1;
    contacts.push_back(c);
    fingers.push_back(
        {&tip, math::RigidTransform(Eigen::Translation3d(s * 0.06 * Vector3::UnitX()))});
  }
  const GraspContacts grasp =
      ObjectGraspFromContacts(contacts, object, math::RigidTransform::Identity(), fingers, {});
  // R' = R'' = 1/(1/0.05 + 1/0.01) = 8.333 mm: δ = sqrt(0.015/(1.5e6 π 8.333e-3)) = 0.61804 mm,
  // a = b = sqrt(2 δ R') = 3.2095 mm, limit = 8 a / 15 = 1.7117 mm (µ = 1).
  ASSERT_EQ(grasp.contacts.size(), 2u);
  for (const GraspContact& c : grasp.contacts) EXPECT_NEAR(c.torsion, 1.7117e-3, 1.7117e-3 * 0.02);
  EXPECT_FALSE(
      EvaluateGrasp(ObjectGraspFromContacts(contacts, object, math::RigidTransform::Identity()))
          .force_closure);
  EXPECT_TRUE(EvaluateGrasp(grasp).force_closure);
  EXPECT_THROW(
      ObjectGraspFromContacts(contacts, object, math::RigidTransform::Identity(), {fingers[0]}, {}),
      InputError);
}

}  // namespace
}  // namespace graspsim::grasp
