#include "graspsim/multibody/puma560_ik.h"

#include <cmath>
#include <limits>
#include <string>

#include "graspsim/common/error.h"

namespace graspsim::multibody {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAngleSlack = 1e-9;  // rad: how far from ±90° or 0 a twist may be read as such

bool Near(double value, double expected) { return std::abs(value - expected) < kAngleSlack; }

// θ into (−π, π].
double Wrap(double angle) {
  angle = std::remainder(angle, 2 * kPi);
  return angle <= -kPi ? angle + 2 * kPi : angle;
}

// Of q + 2πk, the value inside [min, max] nearest `reference`; q wrapped near the reference when
// no turn fits (the solution is then outside the limits).
double WrapIntoLimits(double q, const JointModel& joint, double reference, bool* within) {
  const double base = reference + Wrap(q - reference);
  double best = base;
  *within = false;
  for (int k = -2; k <= 2; ++k) {
    const double candidate = base + 2 * kPi * k;
    if (candidate < joint.min_value - 1e-12 || candidate > joint.max_value + 1e-12) continue;
    if (!*within || std::abs(candidate - reference) < std::abs(best - reference)) best = candidate;
    *within = true;
  }
  return best;
}

}  // namespace

std::string CheckPuma560Structure(const RobotModel& model) {
  if (model.chains.empty()) return "no chain";
  const auto& joints = model.chains[0].joints;
  if (joints.size() != 6) return "chain 0 has " + std::to_string(joints.size()) + " joints, not 6";
  for (int j = 0; j < 6; ++j) {
    const JointModel& joint = joints[j];
    if (joint.type != JointType::kRevolute) return "joint " + std::to_string(j) + " not revolute";
    if (joint.dof < 0 || joint.dof >= static_cast<int>(model.dofs.size()) || joint.ratio == 0 ||
        model.dofs[joint.dof].joints.size() != 1)
      return "joint " + std::to_string(j) + " is not driven by a DOF of its own";
  }
  const double half = kPi / 2;
  if (!Near(joints[0].alpha, half) || joints[0].a != 0) return "joint 0 is not α = 90°, a = 0";
  if (!Near(joints[1].alpha, 0) || !(joints[1].a != 0)) return "joint 1 is not α = 0, a ≠ 0";
  if (!Near(joints[2].alpha, -half)) return "joint 2 is not α = −90°";
  if (!Near(std::abs(joints[3].alpha), half) || joints[3].a != 0)
    return "joint 3 is not α = ±90°, a = 0";
  if (!Near(std::abs(joints[4].alpha), half) || joints[4].a != 0 || joints[4].d != 0)
    return "joint 4 is not α = ±90° with d = a = 0";
  if (std::hypot(joints[2].a, joints[3].d) == 0) return "the forearm has no length";
  return "";
}

std::optional<std::array<Puma560Solution, 8>> CalcPuma560Solutions(
    const RobotModel& model, const math::RigidTransform& X_0End,
    const std::array<double, 6>& reference) {
  if (const std::string misfit = CheckPuma560Structure(model); !misfit.empty())
    throw InputError(InputLocation{model.source_file, 0, "robot " + model.name},
                     "no PUMA 560 closed form: " + misfit);
  const auto& joints = model.chains[0].joints;

  // Wrist centre: the origin of joints 4 and 5's frames. The end frame is it moved by joint 5's
  // d along the wrist axis z5 and a along the end's x; z5 is the end's z turned back by α5.
  const math::Matrix3 R_0End = X_0End.linear();
  const JointModel& last = joints[5];
  const math::Vector3 z5 = R_0End * math::Vector3(0, std::sin(last.alpha), std::cos(last.alpha));
  const math::Vector3 p_0W = X_0End.translation() - last.d * z5 - last.a * R_0End.col(0);

  // Shoulder. After joint 0 the arm moves in a plane whose normal z1 = (s0, −c0, 0) is offset by
  // D = d1 + d2 (both d along parallel axes): s0·px − c0·py = D, i.e. ρ sin(θ0 − φ) = D.
  const double D = joints[1].d + joints[2].d;
  const double px = p_0W.x(), py = p_0W.y(), pz = p_0W.z() - joints[0].d;
  const double rho = std::hypot(px, py);
  if (rho < std::abs(D) || rho == 0) return std::nullopt;
  const double phi = std::atan2(py, px);
  const double lean = std::asin(D / rho);
  const double theta0[2] = {phi + lean, phi + kPi - lean};  // right, left

  // Elbow. In the plane (x1, y1) the wrist is at a2·(c1, s1) + L·(cos(θ1+ψ), sin(θ1+ψ)) with the
  // forearm L = |(a3, d4)| at the angle β = atan2(d4, a3) from joint 2's x, ψ = θ2 + β.
  const double a2 = joints[1].a, a3 = joints[2].a, d4 = joints[3].d;
  const double L = std::hypot(a3, d4), beta = std::atan2(d4, a3);
  const double reach2 = px * px + py * py - D * D + pz * pz;  // u² + v², the same for both θ0
  double cos_psi = (reach2 - a2 * a2 - L * L) / (2 * a2 * L);
  if (std::abs(cos_psi) > 1 + 1e-12) return std::nullopt;
  cos_psi = std::max(-1.0, std::min(1.0, cos_psi));
  const double psi_magnitude = std::acos(cos_psi);

  // Wrist: M = R3ᵀ·R_End·Rx(−α5) = Rz(θ3)·Rx(α3)·Rz(θ4)·Rx(α4)·Rz(θ5), whose third column is
  // (t·c3·s4, t·s3·s4, −s·t·c4) for α3 = s·90°, α4 = t·90°.
  const double s = joints[3].alpha > 0 ? 1 : -1, t = joints[4].alpha > 0 ? 1 : -1;
  const math::Matrix3 Rx_last_inv =
      Eigen::AngleAxisd(-last.alpha, math::Vector3::UnitX()).toRotationMatrix();

  std::array<Puma560Solution, 8> solutions;
  int index = 0;
  for (int shoulder = 0; shoulder < 2; ++shoulder)
    for (int elbow = 0; elbow < 2; ++elbow) {
      const double th0 = theta0[shoulder];
      const double u = std::cos(th0) * px + std::sin(th0) * py, v = pz;
      const double psi = elbow == 0 ? psi_magnitude : -psi_magnitude;
      const double th1 = std::atan2(v, u) - std::atan2(L * std::sin(psi), a2 + L * std::cos(psi));
      const double th2 = psi - beta;
      const double q0 = th0 - joints[0].offset, q1 = th1 - joints[1].offset,
                   q2 = th2 - joints[2].offset;
      const math::RigidTransform X_03 =
          joints[0].CalcTransform(q0) * joints[1].CalcTransform(q1) * joints[2].CalcTransform(q2);
      const math::Matrix3 M = X_03.linear().transpose() * R_0End * Rx_last_inv;
      const double c4 = -s * t * M(2, 2);
      const double s4_magnitude = std::hypot(M(0, 2), M(1, 2));
      for (int flip = 0; flip < 2; ++flip) {
        Puma560Solution& solution = solutions[index++];
        solution.shoulder_left = shoulder == 1;
        solution.elbow_up = elbow == 0;
        solution.wrist_flipped = flip == 1;
        const double w = flip == 0 ? 1 : -1;
        const double th4 = std::atan2(w * s4_magnitude, c4);
        const double th3 = s4_magnitude > 1e-12 ? std::atan2(t * w * M(1, 2), t * w * M(0, 2))
                                                : reference[3] + joints[3].offset;
        const math::Matrix3 R_35 = (Eigen::AngleAxisd(th3, math::Vector3::UnitZ()) *
                                    Eigen::AngleAxisd(joints[3].alpha, math::Vector3::UnitX()) *
                                    Eigen::AngleAxisd(th4, math::Vector3::UnitZ()) *
                                    Eigen::AngleAxisd(joints[4].alpha, math::Vector3::UnitX()))
                                       .toRotationMatrix();
        const math::Matrix3 Rz5 = R_35.transpose() * M;
        const double th5 = std::atan2(Rz5(1, 0), Rz5(0, 0));
        const double q[6] = {
            q0, q1, q2, th3 - joints[3].offset, th4 - joints[4].offset, th5 - joints[5].offset};
        solution.within_limits = true;
        for (int j = 0; j < 6; ++j) {
          bool within = false;
          solution.joint_values[j] = WrapIntoLimits(q[j], joints[j], reference[j], &within);
          const DofModel& dof = model.dofs[joints[j].dof];
          const double dof_value = solution.joint_values[j] / joints[j].ratio;
          within =
              within && dof_value >= dof.min_value - 1e-12 && dof_value <= dof.max_value + 1e-12;
          solution.within_limits = solution.within_limits && within;
        }
      }
    }
  return solutions;
}

std::optional<IkResult> SolvePuma560Ik(const RobotModel& model, const RobotState& state,
                                       const math::RigidTransform& X_WPalm, const IkTarget& target,
                                       const IkOptions& options) {
  if (target.position_only || target.chain != 0 || !CheckPuma560Structure(model).empty())
    return std::nullopt;
  ValidateState(model, state);
  const auto& joints = model.chains[0].joints;
  const auto q = CalcJointValues(model, state);
  std::array<double, 6> reference;
  for (int j = 0; j < 6; ++j) reference[j] = q[0][j];
  const math::RigidTransform X_0End = (X_WPalm * model.chains[0].X_PalmBase).inverse() *
                                      target.X_WTarget * target.X_EndTool.inverse();
  const auto solutions = CalcPuma560Solutions(model, X_0End, reference);

  const Puma560Solution* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  std::vector<double> values = state.dof_values;
  if (solutions)
    for (const Puma560Solution& solution : *solutions) {
      if (!solution.within_limits) continue;
      double distance = 0;
      for (int j = 0; j < 6; ++j) {
        const int d = joints[j].dof;
        const double change = solution.joint_values[j] / joints[j].ratio - state.dof_values[d];
        distance += change * change;
      }
      if (distance < best_distance) {
        best_distance = distance;
        best = &solution;
      }
    }

  if (!best) {
    // Nothing exact: the iterative solver finds the closest configuration within the limits.
    IkResult result = SolveIkByDampedLeastSquares(model, state, X_WPalm, target, options);
    result.solver = "PUMA 560 closed form, then damped least squares";
    if (!result.converged)
      result.reason = (solutions ? "all 8 closed-form solutions leave the joint limits; "
                                 : "the wrist centre is out of the arm's reach; ") +
                      result.reason;
    return result;
  }
  for (int j = 0; j < 6; ++j) values[joints[j].dof] = best->joint_values[j] / joints[j].ratio;
  IkResult result;
  result.solver = "PUMA 560 closed form";
  result.dof_values = values;
  CalcIkError(model, state, values, X_WPalm, target, &result.position_error,
              &result.orientation_error);
  result.converged = result.position_error <= options.position_tolerance &&
                     result.orientation_error <= options.orientation_tolerance;
  if (!result.converged) result.reason = "closed-form solution misses the target (rounding)";
  return result;
}

}  // namespace graspsim::multibody
