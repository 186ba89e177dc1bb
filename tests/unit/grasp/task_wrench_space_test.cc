// Task wrench space quality against boxes and balls whose fit is worked out by hand.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "closed_form_grasps.h"
#include "graspsim/common/error.h"
#include "graspsim/grasp/grasp_quality.h"
#include "graspsim/grasp/task_wrench_space.h"

namespace graspsim::grasp {
namespace {

std::vector<Wrench> BoxCorners(const Wrench& half) {
  std::vector<Wrench> points;
  for (int corner = 0; corner < 64; ++corner) {
    Wrench w;
    for (int k = 0; k < 6; ++k) w[k] = (corner >> k & 1) ? half[k] : -half[k];
    points.push_back(w);
  }
  return points;
}

WrenchSpace HullOf(const std::vector<Wrench>& points) {
  return BuildWrenchSpace({ContactWrenches(points)}, {});
}

TEST(TaskWrenchSpace, BoxInBox) {
  // GWS: the box of half-sizes g; TWS: the box of half-sizes t. k·t_i ≤ g_i for every i, so
  // k = min g_i / t_i.
  Wrench g, t;
  g << 1, 2, 3, 0.5, 0.5, 1;
  t << 0.5, 0.5, 2, 0.1, 1, 0.25;
  const TaskWrenchQuality q =
      CalcTaskWrenchQuality(HullOf(BoxCorners(g)), TaskWrenchPoints{BoxCorners(t)});
  EXPECT_NEAR(q.scale, 0.5, 1e-12);  // g_4 / t_4 = 0.5 / 1
  EXPECT_TRUE(q.problem.empty());
  ASSERT_GE(q.limiting_facet, 0);
}

TEST(TaskWrenchSpace, UnitBallGivesEpsilon) {
  // A real force-closure grasp: six frictional contacts at the face centres of a cube.
  const GraspContacts grasp = testing::CubeFaceCentreGrasp(0.4);
  const WrenchSpace space = BuildWrenchSpace(CalcGraspWrenches(grasp, 8), {});
  const GraspQuality quality = CalcGraspQuality(space);
  ASSERT_TRUE(quality.force_closure);
  const TaskWrenchQuality ball = CalcTaskWrenchQuality(space, TaskWrenchEllipsoid{});
  EXPECT_NEAR(ball.scale, quality.epsilon, 1e-12);
  // A ball of radius 2 fits half as far.
  TaskWrenchEllipsoid big;
  big.A *= 2;
  EXPECT_NEAR(CalcTaskWrenchQuality(space, big).scale, quality.epsilon / 2, 1e-12);
}

TEST(TaskWrenchSpace, EllipsoidInBox) {
  // Axis-aligned ellipsoid with semi-axes s in the box of half-sizes g: k = min g_i / s_i.
  Wrench g, s;
  g << 1, 1, 1, 1, 1, 1;
  s << 0.5, 0.25, 0.1, 0.2, 0.4, 0.3;
  TaskWrenchEllipsoid tws;
  tws.A = s.asDiagonal();
  EXPECT_NEAR(CalcTaskWrenchQuality(HullOf(BoxCorners(g)), tws).scale, 2, 1e-12);
  // An off-centre ellipsoid: the facet x0 ≤ 1 gives k (c0 + s0) ≤ 1.
  tws.centre[0] = 0.5;
  EXPECT_NEAR(CalcTaskWrenchQuality(HullOf(BoxCorners(g)), tws).scale, 1, 1e-12);
}

TEST(TaskWrenchSpace, OneTaskWrench) {
  // A single wrench w in the box [−1, 1]^6: k = 1 / max |w_i|.
  Wrench w;
  w << 0.2, -0.5, 0.1, 0, 0.25, 0;
  const TaskWrenchQuality q =
      CalcTaskWrenchQuality(HullOf(BoxCorners(Wrench::Ones())), TaskWrenchPoints{{w}});
  EXPECT_NEAR(q.scale, 2, 1e-12);
  // The origin alone fits at any scale.
  const TaskWrenchQuality zero =
      CalcTaskWrenchQuality(HullOf(BoxCorners(Wrench::Ones())), TaskWrenchPoints{{Wrench::Zero()}});
  EXPECT_EQ(zero.scale, std::numeric_limits<double>::infinity());
  EXPECT_EQ(zero.limiting_facet, -1);
}

TEST(TaskWrenchSpace, WithoutForceClosure) {
  // GWS = box [1, 3] × [−1, 1]^5, origin outside. The task wrench e0 fits for k ∈ [1, 3]: the
  // largest is 3. A TWS containing the origin never fits.
  std::vector<Wrench> points = BoxCorners(Wrench::Ones());
  for (Wrench& p : points) p[0] += 2;
  const WrenchSpace space = HullOf(points);
  ASSERT_FALSE(CalcGraspQuality(space).force_closure);
  EXPECT_NEAR(CalcTaskWrenchQuality(space, TaskWrenchPoints{{Wrench::Unit(0)}}).scale, 3, 1e-12);
  const TaskWrenchQuality ball = CalcTaskWrenchQuality(space, TaskWrenchEllipsoid{});
  EXPECT_EQ(ball.scale, -1);
  EXPECT_FALSE(ball.problem.empty());
  // A task wrench pointing away from the space: no scale.
  const TaskWrenchQuality away = CalcTaskWrenchQuality(space, TaskWrenchPoints{{-Wrench::Unit(0)}});
  EXPECT_EQ(away.scale, -1);
  EXPECT_FALSE(away.problem.empty());
  // w = e0 + 0.5 e1 needs 1 ≤ k ≤ 3 along e0 and k·0.5 ≤ 1 along e1: largest 2.
  Wrench w = Wrench::Unit(0);
  w[1] = 0.5;
  EXPECT_NEAR(CalcTaskWrenchQuality(space, TaskWrenchPoints{{w}}).scale, 2, 1e-12);
}

TEST(TaskWrenchSpace, NoHullAndBadInput) {
  const WrenchSpace flat = HullOf({Wrench::Unit(0), -Wrench::Unit(0)});
  const TaskWrenchQuality q = CalcTaskWrenchQuality(flat, TaskWrenchEllipsoid{});
  EXPECT_EQ(q.scale, -1);
  EXPECT_NE(q.problem.find("no grasp wrench space hull"), std::string::npos);
  EXPECT_THROW(CalcTaskWrenchQuality(flat, TaskWrenchPoints{}), InputError);
  TaskWrenchEllipsoid nan;
  nan.A(2, 3) = std::nan("");
  EXPECT_THROW(CalcTaskWrenchQuality(flat, nan), InputError);
}

}  // namespace
}  // namespace graspsim::grasp
