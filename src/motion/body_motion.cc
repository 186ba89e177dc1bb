// Rigid motion of a robot base (with everything mounted on it) or a world body to first contact.
#include <cmath>

#include "graspsim/multibody/platform_kinematics.h"
#include "motion/internal_advancement.h"

namespace graspsim::motion {
namespace {

using math::RigidTransform;
using math::Vector3;

// A straight path from X0 to X1: translation linear in s ∈ [0, 1], rotation by slerp, i.e. a
// constant angular velocity ω_W (per unit s) about a fixed world axis.
struct RigidPath {
  RigidTransform X0, X1;
  Vector3 v_W, w_W;
  Eigen::AngleAxisd R_01;

  RigidPath(const RigidTransform& from, const RigidTransform& to)
      : X0(from), X1(to), R_01(from.linear().transpose() * to.linear()) {
    v_W = to.translation() - from.translation();
    w_W = from.linear() * (R_01.angle() * R_01.axis());
  }
  RigidTransform At(double s) const {
    if (s >= 1) return X1;
    RigidTransform X = RigidTransform::Identity();
    X.linear() = X0.linear() * Eigen::AngleAxisd(s * R_01.angle(), R_01.axis()).toRotationMatrix();
    X.translation() = X0.translation() + s * v_W;
    return X;
  }
};

// Moves the bodies marked in `carried` by the path applied through `place`, which must set the
// moving frame to a pose and update the state's body poses.
MotionResult MoveRigidly(const Scene& scene, SceneState* state, const std::vector<bool>& carried,
                         const RigidPath& path,
                         const std::function<void(const RigidTransform&)>& place,
                         const MotionOptions& options) {
  MotionResult result;
  const auto& X = state->X_WBody;
  const Vector3 origin = path.X0.translation();
  // An existing contact blocks the move if its point would start moving into the other body.
  for (const auto& contact : state->contacts) {
    if (!carried[contact.body] || carried[contact.other]) continue;
    const Vector3 v = path.v_W + path.w_W.cross(contact.p_W - origin);
    if (v.dot(contact.nhat_W) < -1e-9 * std::max(1.0, v.norm())) {
      result.status = MotionStatus::kBlocked;
      result.fraction = 0;
      result.message = "a contact of " + scene.collision().name(contact.body) + " with " +
                       scene.collision().name(contact.other) + " prevents the motion";
      return result;
    }
  }
  internal::Advancer advancer(scene, state, internal::PairsWithMoving(scene, carried, true),
                              options);
  if (advancer.AnyColliding()) {
    result.status = MotionStatus::kStartsInCollision;
    result.fraction = 0;
    result.message = "the moving bodies interpenetrate another body before moving";
    return result;
  }
  // Points of a carried body move at v + ω × (p − origin): |v| plus |ω| × their distance from
  // the rotation axis through the moving frame's origin, an axis fixed in the body frame.
  std::vector<collision::PointSpeedBound> speeds(scene.collision().body_count());
  const double w = path.w_W.norm();
  for (size_t b = 0; b < carried.size(); ++b) {
    if (!carried[b]) continue;
    auto& speed = speeds[b];
    speed.linear = path.v_W.norm();
    if (speed.linear > 0) speed.linear_direction = path.v_W / speed.linear;
    speed.linear_fixed_in_world = true;
    speed.angular_speed = w;
    if (w > 0) {
      collision::PointSpeedBound::Rotation rotation;
      rotation.rate = w;
      rotation.point_B = X[b].inverse() * origin;
      rotation.axis_B = X[b].linear().transpose() * (path.w_W / w);
      speed.rotations.push_back(rotation);
    }
  }
  advancer.SetSpeeds(0, std::move(speeds));
  const auto outcome = advancer.Advance(0, 1, [&](double s) { place(path.At(s)); });
  internal::RefreshContacts(scene, state, &advancer, outcome.s, options);
  result.fraction = outcome.s;
  result.distance_queries = advancer.queries();
  result.steps = advancer.steps();
  if (outcome.failsafe) {
    result.status = MotionStatus::kFailsafe;
    result.message = "gave up after " + std::to_string(options.max_steps) + " steps";
  } else if (outcome.contact) {
    result.status = MotionStatus::kContact;
  } else {
    result.status = MotionStatus::kReached;
  }
  return result;
}

// A mounted robot's base follows the path through its parent's inverse kinematics: waypoints
// no farther apart than kWaypointStep and kWaypointTurn (GraspIt!'s 5 mm and 5° steps of a
// move), each solved from the last (tracking), and the parent's DOFs driven in a straight line
// between them by the DOF motion, which stops at first contact with its per-joint rules.
MotionResult MoveMountedRobotTo(const Scene& scene, SceneState* state, int robot,
                                const RigidTransform& X_WTarget, const MotionOptions& options) {
  constexpr double kWaypointStep = 5e-3;                   // m
  constexpr double kWaypointTurn = 0.0872664625997164788;  // rad: 5°
  const auto& world = scene.world();
  const std::string& name = world.robots[robot].model->name;
  multibody::PlatformIkOptions ik;
  ik.levels = 1;
  if (!X_WTarget.matrix().allFinite())
    return {MotionStatus::kRefused, 0, "the target pose of " + name + " is not finite", 0, 0};
  // The end first: a target out of the arm's reach is refused before anything moves.
  const auto end = multibody::SolvePlatformIk(world, state->world, robot, X_WTarget, ik);
  if (!end.converged)
    return {MotionStatus::kRefused, 0,
            "robot " + name + " is mounted and its parent cannot put it there: " + end.reason, 0,
            0};
  const int parent = end.carriers.front().robot;
  const RigidPath path(state->poses.robots[robot].X_WPalm, X_WTarget);
  const int waypoints =
      std::max(1, static_cast<int>(std::ceil(
                      std::max(path.v_W.norm() / kWaypointStep, path.w_W.norm() / kWaypointTurn))));
  MotionResult result;
  for (int k = 1; k <= waypoints; ++k) {
    // path.At(1) is X_WTarget exactly: the last waypoint is the target.
    const auto solution = multibody::SolvePlatformIk(
        world, state->world, robot, path.At(static_cast<double>(k) / waypoints), ik);
    if (!solution.converged) {
      result.status = MotionStatus::kRefused;
      result.message = "the parent of " + name + " cannot follow the path beyond " +
                       std::to_string(result.fraction) + " of it: " + solution.reason;
      return result;
    }
    const auto& current = state->world.robots[parent].dof_values;
    const auto& targets = solution.carriers.front().dof_values;
    std::vector<double> rates(targets.size());
    for (size_t d = 0; d < targets.size(); ++d) rates[d] = std::abs(targets[d] - current[d]);
    const MotionResult step = MoveDofsToContact(scene, state, parent, targets, rates, options);
    result.distance_queries += step.distance_queries;
    result.steps += step.steps;
    result.fraction = (k - 1 + step.fraction) / waypoints;
    if (step.status != MotionStatus::kReached) {
      result.status = step.status;
      result.message = step.message;
      return result;
    }
  }
  result.status = MotionStatus::kReached;
  result.fraction = 1;
  return result;
}

}  // namespace

const char* ToString(MotionStatus status) {
  switch (status) {
    case MotionStatus::kReached:
      return "reached";
    case MotionStatus::kContact:
      return "contact";
    case MotionStatus::kBlocked:
      return "blocked";
    case MotionStatus::kStartsInCollision:
      return "starts_in_collision";
    case MotionStatus::kRefused:
      return "refused";
    case MotionStatus::kFailsafe:
      return "failsafe";
  }
  return "unknown";
}

MotionResult MoveRobotTo(const Scene& scene, SceneState* state, int robot,
                         const RigidTransform& X_WTarget, const MotionOptions& options) {
  if (robot < 0 || robot >= static_cast<int>(scene.world().robots.size()))
    return {MotionStatus::kRefused, 0, "no robot " + std::to_string(robot), 0, 0};
  if (scene.world().FindParentConnection(robot))
    return MoveMountedRobotTo(scene, state, robot, X_WTarget, options);
  const int n = scene.collision().body_count();
  std::vector<bool> carried(n, false);
  for (int b : scene.carried_bodies(robot)) carried[b] = true;
  const RigidPath path(state->world.X_WRobot[robot], X_WTarget);
  return MoveRigidly(
      scene, state, carried, path,
      [&](const RigidTransform& X_WPalm) {
        state->world.X_WRobot[robot] = X_WPalm;
        UpdatePoses(scene, state);
      },
      options);
}

MotionResult MoveBodyTo(const Scene& scene, SceneState* state, int body,
                        const RigidTransform& X_WTarget, const MotionOptions& options) {
  if (body < 0 || body >= static_cast<int>(scene.world().bodies.size()))
    return {MotionStatus::kRefused, 0, "no body " + std::to_string(body), 0, 0};
  std::vector<bool> carried(scene.collision().body_count(), false);
  const int collision_body = scene.world_body(body);
  carried[collision_body] = true;
  const RigidPath path(state->world.X_WBody[body], X_WTarget);
  return MoveRigidly(
      scene, state, carried, path,
      [&](const RigidTransform& X_WB) {
        state->world.X_WBody[body] = X_WB;
        state->poses.X_WBody[body] = X_WB;
        state->X_WBody[collision_body] = X_WB;
      },
      options);
}

MotionResult ApproachToContact(const Scene& scene, SceneState* state, int robot, double distance,
                               const MotionOptions& options) {
  if (robot < 0 || robot >= static_cast<int>(scene.world().robots.size()))
    return {MotionStatus::kRefused, 0, "no robot " + std::to_string(robot), 0, 0};
  const auto& model = *scene.world().robots[robot].model;
  const RigidTransform& X_WPalm = state->poses.robots[robot].X_WPalm;
  RigidTransform X_WTarget = X_WPalm;
  X_WTarget.translation() += X_WPalm.linear() * model.approach.direction_Palm * distance;
  return MoveRobotTo(scene, state, robot, X_WTarget, options);
}

}  // namespace graspsim::motion
