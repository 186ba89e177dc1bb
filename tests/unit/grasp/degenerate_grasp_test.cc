// Grasps that cannot resist every wrench: "not force closure" and ε = −1, never a crash, a hang
// or a qhull message on stderr.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "closed_form_grasps.h"
#include "grasp/internal_convex_hull.h"
#include "graspsim/common/error.h"
#include "graspsim/grasp/grasp_quality.h"
#include "random_grasps.h"

namespace graspsim::grasp {
namespace {

using math::Vector3;

void ExpectNotForceClosureQuietly(const GraspContacts& grasp, WrenchSpaceNorm norm) {
  GraspQualityOptions options;
  options.space.norm = norm;
  options.space.volume = true;
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  const GraspQuality quality = EvaluateGrasp(grasp, options);
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(quality.force_closure);
  EXPECT_EQ(quality.epsilon, -1);
  EXPECT_EQ(err, "");
  EXPECT_EQ(out, "");
  ASSERT_TRUE(quality.volume);
  EXPECT_GE(*quality.volume, 0);
}

TEST(DegenerateGrasps, NoneToSixFrictionlessContacts) {
  // Six frictionless wrenches give at most six points (L1) or a 6-D parallelotope corner at the
  // origin (L∞): the origin is never strictly inside.
  std::mt19937 random(3);
  for (int count = 0; count <= 6; ++count) {
    SCOPED_TRACE(count);
    const GraspContacts grasp = testing::RandomSphereGrasp(random, count, 0);
    ExpectNotForceClosureQuietly(grasp, WrenchSpaceNorm::kL1);
    ExpectNotForceClosureQuietly(grasp, WrenchSpaceNorm::kLinf);
  }
}

TEST(DegenerateGrasps, CoplanarFrictionlessContacts) {
  // Contacts around a circle in z = 0 with in-plane normals: forces in the plane, torques about
  // z only — a 3-D wrench set.
  const GraspContacts grasp = testing::CoplanarCircleGrasp();
  ExpectNotForceClosureQuietly(grasp, WrenchSpaceNorm::kL1);
  ExpectNotForceClosureQuietly(grasp, WrenchSpaceNorm::kLinf);
}

TEST(DegenerateGrasps, ParallelNormals) {
  // Every normal +z: frictionless, a 3-D set (f_z, τ_x, τ_y); with friction a full 6-D hull, but
  // every force has f_z = 1, so the origin is outside.
  std::mt19937 random(5);
  for (double mu : {0.0, 0.5}) {
    SCOPED_TRACE(mu);
    ExpectNotForceClosureQuietly(testing::ParallelNormalsGrasp(random, mu), WrenchSpaceNorm::kL1);
  }
}

TEST(DegenerateGrasps, RepeatedContacts) {
  // The same frictional contact eight times: eight identical cones, a 3-D set of forces.
  ExpectNotForceClosureQuietly(testing::RepeatedContactGrasp(), WrenchSpaceNorm::kL1);
}

TEST(DegenerateGrasps, TooLargeALinfSpaceIsRefusedWithTheCount) {
  // Only the hull needs the points (the support search, without volume, needs none).
  std::mt19937 random(11);
  GraspQualityOptions options;
  options.space.norm = WrenchSpaceNorm::kLinf;
  options.space.volume = true;
  const GraspContacts grasp = testing::RandomSphereGrasp(random, 8, 0.5);  // 9^8 points
  try {
    EvaluateGrasp(grasp, options);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("more than 200000 points"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace graspsim::grasp

namespace graspsim::grasp::internal {
namespace {

TEST(AffineDimension, CountsTheDirectionsThePointsSpan) {
  EXPECT_EQ(CalcAffineDimension({}), 0);
  EXPECT_EQ(CalcAffineDimension({Wrench::Ones()}), 0);
  std::vector<Wrench> points{Wrench::Zero()};
  for (int i = 0; i < 6; ++i) {
    points.push_back(Wrench::Unit(i) * (i + 1));
    EXPECT_EQ(CalcAffineDimension(points), i + 1);
    // A point in the span already there adds no direction.
    points.push_back(points[1] * 0.5 + points.back() * 0.25);
    EXPECT_EQ(CalcAffineDimension(points), i + 1);
  }
}

}  // namespace
}  // namespace graspsim::grasp::internal
