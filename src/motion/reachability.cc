#include "graspsim/motion/reachability.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "graspsim/common/error.h"

namespace graspsim::motion {
namespace {

using math::RigidTransform;
using multibody::WorldState;

// Colliding pairs among those with a body in `moved`, at the poses X.
std::vector<std::pair<int, int>> CollidingPairs(const Scene& scene, const std::vector<bool>& moved,
                                                const std::vector<bool>& checked_against,
                                                const std::vector<RigidTransform>& X) {
  const auto& model = scene.collision();
  std::vector<std::pair<int, int>> colliding;
  for (const auto& [a, b] : model.candidate_pairs()) {
    const bool a_moves = moved[a], b_moves = moved[b];
    if (!a_moves && !b_moves) continue;
    if (!(a_moves ? checked_against[b] : checked_against[a])) continue;
    if (collision::CalcCollision(model.geometry(a), X[a], model.geometry(b), X[b]))
      colliding.emplace_back(a, b);
  }
  return colliding;
}

std::vector<std::pair<std::string, std::string>> Named(
    const Scene& scene, const std::vector<std::pair<int, int>>& pairs) {
  std::vector<std::pair<std::string, std::string>> names;
  for (const auto& [a, b] : pairs)
    names.emplace_back(scene.collision().name(a), scene.collision().name(b));
  return names;
}

std::string Describe(const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::string text;
  const size_t shown = std::min<size_t>(pairs.size(), 3);
  for (size_t i = 0; i < shown; ++i)
    text += (i ? ", " : "") + pairs[i].first + " with " + pairs[i].second;
  if (pairs.size() > shown) text += " and " + std::to_string(pairs.size() - shown) + " more";
  return text;
}

std::vector<bool> Flags(int n, const std::vector<int>& bodies) {
  std::vector<bool> flags(n, false);
  for (int b : bodies) flags[b] = true;
  return flags;
}

}  // namespace

ReachResult CalcReach(const Scene& scene, const WorldState& state, int robot,
                      const RigidTransform& X_WBase, const ReachOptions& options) {
  const auto& world = scene.world();
  const multibody::WorldPoses poses = multibody::CalcWorldPoses(world, state);  // validates
  const std::vector<multibody::Carrier> carriers = multibody::CalcCarriers(world, robot);
  if (!X_WBase.matrix().allFinite()) throw InputError("hand pose is not finite");
  const int n = scene.collision().body_count();
  const std::vector<bool> everything(n, true);
  ReachResult result;
  result.state = state;

  // The robot itself at the pose, its carriers aside: if it collides there, no platform helps.
  const int root = carriers.empty() ? robot : carriers.back().robot;
  const std::vector<bool> carried = Flags(n, scene.carried_bodies(robot));
  std::vector<bool> outside = Flags(n, scene.carried_bodies(root));
  outside.flip();
  {
    std::vector<RigidTransform> X = scene.collision().CalcBodyPoses(poses);
    const RigidTransform shift = X_WBase * poses.robots[robot].X_WPalm.inverse();
    for (int b : scene.carried_bodies(robot)) X[b] = shift * X[b];
    const auto colliding = CollidingPairs(scene, carried, outside, X);
    if (!colliding.empty()) {
      result.collisions = Named(scene, colliding);
      result.reason = "at that pose " + world.robots[robot].model->name +
                      " itself collides: " + Describe(result.collisions);
      return result;
    }
  }
  if (carriers.empty()) {
    // A root robot is placed directly: checked above against everything else.
    result.reachable = true;
    result.state.X_WRobot[robot] = X_WBase;
    multibody::StorePalmPoses(multibody::CalcWorldPoses(world, result.state), &result.state);
    result.configurations_tried = 1;
    result.configurations_reaching = 1;
    return result;
  }

  std::mt19937_64 random(options.seed);
  const int levels =
      std::min<int>(std::max(options.ik.levels, 1), static_cast<int>(carriers.size()));
  const auto& parent_model = *world.robots[carriers.front().robot].model;
  const double arm_reach = multibody::CalcCarrierReach(world, carriers.front());
  auto randomize = [&](const multibody::RobotModel& model, std::vector<double>* values) {
    for (size_t d = 0; d < model.dofs.size(); ++d)
      (*values)[d] = std::uniform_real_distribution<double>(model.dofs[d].min_value,
                                                            model.dofs[d].max_value)(random);
  };
  bool have_reaching = false;
  for (int k = 0; k < std::max(options.configurations, 1); ++k) {
    WorldState start = state;
    // Odd tries start the parent's chain anywhere with the platform where it stands; even ones
    // also move the platform first, so that the parent's base lands at a random point within
    // its reach of the pose (position only: a planar base may not reach that height), and the
    // parent then solves from there.
    if (k > 0) randomize(parent_model, &start.robots[carriers.front().robot].dof_values);
    if (k > 0 && k % 2 == 0 && levels > 1) {
      math::Vector3 u(std::normal_distribution<double>()(random),
                      std::normal_distribution<double>()(random),
                      std::normal_distribution<double>()(random));
      u.normalize();
      math::RigidTransform X_WParentBase = math::RigidTransform::Identity();
      X_WParentBase.translation() =
          X_WBase.translation() +
          std::uniform_real_distribution<double>(0.2, 0.8)(random) * arm_reach * u;
      multibody::PlatformIkOptions placement = options.ik;
      placement.levels = levels - 1;
      placement.position_only = true;
      const auto placed = multibody::SolvePlatformIk(world, start, carriers.front().robot,
                                                     X_WParentBase, placement);
      for (const auto& carrier : placed.carriers)
        start.robots[carrier.robot].dof_values = carrier.dof_values;
    }
    const multibody::PlatformIkResult ik =
        multibody::SolvePlatformIk(world, start, robot, X_WBase, options.ik);
    ++result.configurations_tried;
    WorldState candidate = start;
    for (const auto& carrier : ik.carriers)
      candidate.robots[carrier.robot].dof_values = carrier.dof_values;
    // Which carriers moved, from the parent up to the highest one that did.
    int moved_levels = 0;
    for (int i = 0; i < static_cast<int>(carriers.size()); ++i)
      if (candidate.robots[carriers[i].robot].dof_values !=
          state.robots[carriers[i].robot].dof_values)
        moved_levels = i + 1;
    auto report = [&](const multibody::PlatformIkResult& solution) {
      result.carriers.clear();
      for (int i = 0; i < moved_levels; ++i)
        result.carriers.push_back(
            {carriers[i].robot, candidate.robots[carriers[i].robot].dof_values});
      result.levels_used = moved_levels;
      result.position_error = solution.position_error;
      result.orientation_error = solution.orientation_error;
    };
    if (!ik.converged) {
      if (!have_reaching && (k == 0 || ik.position_error < result.position_error)) {
        report(ik);
        result.reason = ik.reason;
      }
      continue;
    }
    ++result.configurations_reaching;
    const multibody::WorldPoses candidate_poses = multibody::CalcWorldPoses(world, candidate);
    const std::vector<RigidTransform> X = scene.collision().CalcBodyPoses(candidate_poses);
    const int top = carriers[std::max(moved_levels, 1) - 1].robot;
    const auto colliding =
        CollidingPairs(scene, Flags(n, scene.carried_bodies(top)), everything, X);
    if (!have_reaching || colliding.empty()) {
      report(ik);
      result.collisions = Named(scene, colliding);
      have_reaching = true;
    }
    if (colliding.empty()) {
      result.reachable = true;
      result.reason.clear();
      result.collisions.clear();
      multibody::StorePalmPoses(candidate_poses, &candidate);
      result.state = std::move(candidate);
      return result;
    }
  }
  if (result.configurations_reaching == 0)
    result.reason = "out of reach of the platform (" + std::to_string(result.configurations_tried) +
                    " configurations tried; the closest): " + result.reason;
  else
    result.reason = "every configuration that reaches the pose collides (" +
                    std::to_string(result.configurations_reaching) + " of " +
                    std::to_string(result.configurations_tried) +
                    " tried reach it); the first of them: " + Describe(result.collisions);
  return result;
}

}  // namespace graspsim::motion
