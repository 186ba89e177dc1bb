#include "graspsim/grasp/grasp_forces.h"

#include <chrono>
#include <cmath>
#include <string>

#include <ClpSimplex.hpp>

#include "graspsim/common/error.h"

namespace graspsim::grasp {
namespace {

// The pyramid edges of each contact in its own frame, unit normal component: (µ cos θk,
// µ sin θk, 1). A frictionless contact has the normal alone (its m edges would coincide).
std::vector<std::vector<math::Vector3>> PyramidEdges(const GraspKinematics& grasp, int m) {
  std::vector<std::vector<math::Vector3>> edges(grasp.contact_count());
  for (int i = 0; i < grasp.contact_count(); ++i) {
    const double mu = grasp.mu[i];
    if (mu == 0) {
      edges[i].push_back(math::Vector3::UnitZ());
      continue;
    }
    for (int k = 0; k < m; ++k) {
      const double theta = 2 * M_PI * k / m;
      edges[i].emplace_back(mu * std::cos(theta), mu * std::sin(theta), 1);
    }
  }
  return edges;
}

struct LpAnswer {
  int status = -1;  // Clp's: 0 optimal, 1 primal infeasible, others trouble
  Eigen::VectorXd x;
};

// min cᵀx, row_lo ≤ A x ≤ row_hi, col_lo ≤ x ≤ col_hi, with Clp's messages off.
LpAnswer SolveLp(const Eigen::MatrixXd& A, const Eigen::VectorXd& row_lo,
                 const Eigen::VectorXd& row_hi, const Eigen::VectorXd& col_lo,
                 const Eigen::VectorXd& col_hi, const Eigen::VectorXd& c) {
  std::vector<CoinBigIndex> start{0};
  std::vector<int> index;
  std::vector<double> value;
  for (int j = 0; j < A.cols(); ++j) {
    for (int r = 0; r < A.rows(); ++r)
      if (A(r, j) != 0) {
        index.push_back(r);
        value.push_back(A(r, j));
      }
    start.push_back(static_cast<CoinBigIndex>(index.size()));
  }
  ClpSimplex model;
  model.setLogLevel(0);
  model.loadProblem(static_cast<int>(A.cols()), static_cast<int>(A.rows()), start.data(),
                    index.data(), value.data(), col_lo.data(), col_hi.data(), c.data(),
                    row_lo.data(), row_hi.data());
  // Tighter than Clp's 1e-7 so that equilibrium holds to ~1e-9 N for forces of a few newtons.
  model.setPrimalTolerance(1e-10);
  model.setDualTolerance(1e-10);
  model.dual();
  LpAnswer answer;
  answer.status = model.status();
  if (answer.status == 0)
    answer.x = Eigen::Map<const Eigen::VectorXd>(model.getColSolution(), A.cols());
  return answer;
}

}  // namespace

ObjectWrench WeightWrench(double mass) {
  ObjectWrench w = ObjectWrench::Zero();
  w(2) = -mass * kStandardGravity;
  return w;
}

const char* ToString(GraspForceStatus status) {
  switch (status) {
    case GraspForceStatus::kOptimal:
      return "optimal";
    case GraspForceStatus::kNoContacts:
      return "no contacts";
    case GraspForceStatus::kConesCannotBalance:
      return "friction cones cannot balance the load";
    case GraspForceStatus::kEffortLimits:
      return "DOF effort limits exceeded";
    case GraspForceStatus::kSolverFailed:
      return "solver failed";
  }
  return "unknown";
}

GraspForces OptimiseGraspForces(const GraspKinematics& grasp, const ObjectWrench& w_ext,
                                const std::vector<double>& max_effort,
                                const GraspForceOptions& options) {
  const int k = grasp.contact_count();
  const int n = static_cast<int>(grasp.J_h.cols());
  if (grasp.G.rows() != 6 || grasp.G.cols() != 3 * k || grasp.J_h.rows() != 3 * k)
    throw InputError("grasp map " + std::to_string(grasp.G.rows()) + "×" +
                     std::to_string(grasp.G.cols()) + " and hand Jacobian " +
                     std::to_string(grasp.J_h.rows()) + "×" + std::to_string(n) + " do not fit " +
                     std::to_string(k) + " contacts");
  if (static_cast<int>(max_effort.size()) != n)
    throw InputError(std::to_string(max_effort.size()) + " effort limits for " + std::to_string(n) +
                     " DOFs");
  if (options.cone_edges < 3)
    throw InputError("a friction pyramid needs at least 3 edges, not " +
                     std::to_string(options.cone_edges));
  if (!w_ext.allFinite()) throw InputError("the external wrench is not finite");
  for (int i = 0; i < k; ++i)
    if (!(grasp.mu[i] >= 0))
      throw InputError("contact " + std::to_string(i) + " has friction coefficient " +
                       std::to_string(grasp.mu[i]) + " (must be ≥ 0)");
  for (int d = 0; d < n; ++d)
    if (!(max_effort[d] >= 0))
      throw InputError("DOF " + std::to_string(d) + " has max effort " +
                       std::to_string(max_effort[d]) + " (must be ≥ 0; 0 means unlimited)");

  GraspForces out;
  if (k == 0) {
    out.status = GraspForceStatus::kNoContacts;
    out.message = "no hand contact touches the object";
    return out;
  }
  // Unknowns: λ (every pyramid edge of every contact), then t. E maps λ to the stacked contact
  // forces f (3k), so G E λ is the object wrench and J_hᵀ E λ the DOF torques.
  const auto edges = PyramidEdges(grasp, options.cone_edges);
  int lambdas = 0;
  for (const auto& e : edges) lambdas += static_cast<int>(e.size());
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(3 * k, lambdas);
  std::vector<int> first_lambda(k);
  for (int i = 0, col = 0; i < k; ++i) {
    first_lambda[i] = col;
    for (const auto& e : edges[i]) E.block<3, 1>(3 * i, col++) = e;
  }
  std::vector<int> limited;
  if (options.effort_limits)
    for (int d = 0; d < n; ++d)
      if (max_effort[d] > 0) limited.push_back(d);

  const Eigen::MatrixXd GE = grasp.G * E;
  const Eigen::MatrixXd TE = grasp.J_h.transpose() * E;
  auto solve = [&](bool with_efforts) {
    const int effort_rows = with_efforts ? static_cast<int>(limited.size()) : 0;
    const int rows = 6 + k + effort_rows, cols = lambdas + 1;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, cols);
    Eigen::VectorXd lo(rows), hi(rows);
    A.topLeftCorner(6, lambdas) = GE;
    lo.head<6>() = -w_ext;
    hi.head<6>() = -w_ext;
    for (int i = 0; i < k; ++i) {  // normal force of contact i ≤ t (each edge has normal part 1)
      A.block(6 + i, first_lambda[i], 1, edges[i].size()).setOnes();
      A(6 + i, lambdas) = -1;
      lo(6 + i) = -COIN_DBL_MAX;
      hi(6 + i) = 0;
    }
    for (int r = 0; r < effort_rows; ++r) {
      const int d = limited[r];
      A.block(6 + k + r, 0, 1, lambdas) = TE.row(d);
      lo(6 + k + r) = -max_effort[d];
      hi(6 + k + r) = max_effort[d];
    }
    Eigen::VectorXd c = Eigen::VectorXd::Zero(cols);
    c(lambdas) = 1;
    return SolveLp(A, lo, hi, Eigen::VectorXd::Zero(cols),
                   Eigen::VectorXd::Constant(cols, COIN_DBL_MAX), c);
  };

  const auto start = std::chrono::steady_clock::now();
  LpAnswer answer = solve(true);
  if (answer.status == 1 && !limited.empty()) {
    // Tell a load the cones cannot hold from one the motors cannot.
    const LpAnswer unlimited = solve(false);
    if (unlimited.status == 1)
      out.status = GraspForceStatus::kConesCannotBalance;
    else if (unlimited.status == 0)
      out.status = GraspForceStatus::kEffortLimits;
    else
      answer.status = unlimited.status;  // reported as the solver's failure below
  } else if (answer.status == 1) {
    out.status = GraspForceStatus::kConesCannotBalance;
  } else if (answer.status == 0) {
    out.status = GraspForceStatus::kOptimal;
  }
  out.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  switch (out.status) {
    case GraspForceStatus::kOptimal:
      break;
    case GraspForceStatus::kConesCannotBalance:
      out.message = "no contact forces inside the " + std::to_string(options.cone_edges) +
                    "-edge friction pyramids of the " + std::to_string(k) +
                    " contacts balance the external wrench";
      return out;
    case GraspForceStatus::kEffortLimits:
      out.message =
          "the friction cones can balance the external wrench, but only with a DOF "
          "torque beyond its max effort";
      return out;
    default:
      out.status = GraspForceStatus::kSolverFailed;
      out.message = "Clp stopped with status " + std::to_string(answer.status);
      return out;
  }
  const Eigen::VectorXd lambda = answer.x.head(lambdas);
  const Eigen::VectorXd f = E * lambda;
  for (int i = 0; i < k; ++i) out.contact_forces.push_back(f.segment<3>(3 * i));
  out.dof_torques = grasp.J_h.transpose() * f;
  out.max_normal_force = answer.x(lambdas);
  out.residual = (grasp.G * f + w_ext).norm();
  return out;
}

}  // namespace graspsim::grasp
