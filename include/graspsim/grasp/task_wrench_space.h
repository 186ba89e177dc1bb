// Task-oriented grasp quality (the 2004 paper's future direction, after Li & Sastry): how far a
// task wrench space TWS can be scaled and stay inside the grasp wrench space GWS. The largest k
// with k·TWS ⊆ GWS says how strong the weakest task wrench the grasp can still resist is, in
// units of the unit contact forces of the GWS; for the unit ball as TWS it is the ε of §7.3.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "graspsim/grasp/wrench_space.h"

namespace graspsim::grasp {

/// The TWS as its extreme wrenches (the space is their convex hull), in the GWS's units
/// (torques divided by the max radius).
struct TaskWrenchPoints {
  std::vector<Wrench> wrenches;
};

/// The TWS as the ellipsoid {centre + A u : |u| ≤ 1} (A may be singular: a flat ellipsoid).
struct TaskWrenchEllipsoid {
  Wrench centre = Wrench::Zero();
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Identity();
};

struct TaskWrenchQuality {
  /// The largest k ≥ 0 with k·TWS ⊆ GWS: +∞ when nothing limits it (the TWS is the origin
  /// alone), −1 when no k works (`problem` says why).
  double scale = -1;
  /// The facet that stops the scaling (index into WrenchSpace::facets), −1 when none does.
  int limiting_facet = -1;
  std::string problem;
};

/// The support function h(n) = max over the TWS of n·w.
double CalcSupport(const TaskWrenchPoints& tws, const Wrench& n);
double CalcSupport(const TaskWrenchEllipsoid& tws, const Wrench& n);

/// k·TWS ⊆ GWS iff k·h(nf) ≤ −offset_f for every facet f. Facets with h(nf) > 0 bound k from
/// above: k ≤ −offset_f / h(nf). When the GWS does not contain the origin (no force closure) a
/// TWS away from the origin can still fit once it is scaled far enough: facets with h(nf) < 0
/// and the origin outside (offset_f > 0) bound k from below, and the largest k is the upper
/// bound if it is not below the lower one. No hull, or a facet with h(nf) ≈ 0
/// and the origin outside: −1. Throws InputError for an empty or non-finite TWS.
TaskWrenchQuality CalcTaskWrenchQuality(const WrenchSpace& gws, const TaskWrenchPoints& tws);
TaskWrenchQuality CalcTaskWrenchQuality(const WrenchSpace& gws, const TaskWrenchEllipsoid& tws);

}  // namespace graspsim::grasp
