// Grasp force optimisation (reference §7.5; docs/adr/0006-grasp-force-optimisation-lp.md): the
// contact forces that hold an object against an external wrench with the smallest largest
// normal force, inside linearised friction cones and within the DOF effort limits, and the DOF
// torques that produce them. A linear program, solved with COIN-OR Clp.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "graspsim/grasp/grasp_map.h"

namespace graspsim::grasp {

/// Standard gravity (m/s²), along world −z.
constexpr double kStandardGravity = 9.80665;

/// [force (N); torque about the centre of mass (N·m)], world frame.
using ObjectWrench = Eigen::Matrix<double, 6, 1>;

/// The weight of an object of `mass` (kg): m·g along world −z, no torque about its centre of mass.
ObjectWrench WeightWrench(double mass);

enum class GraspForceStatus {
  kOptimal,
  kNoContacts,          ///< nothing touches the object
  kConesCannotBalance,  ///< no forces inside the friction cones balance the wrench
  kEffortLimits,        ///< forces exist, but only with some DOF torque beyond its max effort
  kSolverFailed,        ///< the LP solver stopped without an answer (numerical trouble)
};
const char* ToString(GraspForceStatus status);

struct GraspForceOptions {
  int cone_edges = 8;  ///< m ≥ 3: each cone is the pyramid of edges n + µ(cos θk x + sin θk y)
  /// Whether |τ_d| ≤ max_effort binds. A DOF with max_effort 0 is unlimited: 0 is the value of
  /// a DofModel nobody set (every robot file of ours and GraspIt!'s gives a positive
  /// `<maxEffort>`, §1.4), and a motor that may exert no torque at all would only make every
  /// grasp it takes part in infeasible.
  bool effort_limits = true;
};

struct GraspForces {
  GraspForceStatus status = GraspForceStatus::kSolverFailed;
  std::string message;  ///< why, when not optimal
  /// Per contact, the force the finger applies to the object in its contact frame (x, y
  /// tangential, z normal), N. Empty unless optimal.
  std::vector<math::Vector3> contact_forces;
  Eigen::VectorXd dof_torques;  ///< τ = J_hᵀ f, N·m or N; empty unless optimal
  double max_normal_force = 0;  ///< N, the objective
  double residual = 0;          ///< |G f + w_ext|, N and N·m
  double solve_seconds = 0;     ///< wall time of the LP solve
};

/// Solves min t over pyramid-edge coefficients λ ≥ 0 (f_i = Σ_k λ_ik e_k) with G f = −w_ext,
/// Σ_k λ_ik ≤ t for every contact and, when asked, |J_hᵀ f|_d ≤ max_effort_d for each DOF d with
/// a positive limit. `max_effort` has one entry per DOF (N·m or N). Throws InputError for
/// mismatched sizes, fewer than 3 cone edges, a negative µ or effort, or a non-finite wrench.
GraspForces OptimiseGraspForces(const GraspKinematics& grasp, const ObjectWrench& w_ext,
                                const std::vector<double>& max_effort,
                                const GraspForceOptions& options = {});

}  // namespace graspsim::grasp
