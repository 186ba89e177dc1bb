#include "graspsim/motion/grasp_trial.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "graspsim/multibody/platform_kinematics.h"

namespace graspsim::motion {
namespace {

// A stage that could not run its motion at all ends the trial.
bool Failed(MotionStatus status) {
  return status == MotionStatus::kRefused || status == MotionStatus::kFailsafe ||
         status == MotionStatus::kStartsInCollision;
}

double MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

std::vector<double> OpenDofValues(const multibody::RobotModel& hand) {
  std::vector<double> values;
  for (const auto& dof : hand.dofs)
    values.push_back(dof.default_velocity > 0   ? dof.min_value
                     : dof.default_velocity < 0 ? dof.max_value
                                                : dof.default_value);
  return values;
}

GraspTrialResult RunGraspTrial(const Scene& scene, int hand, int object, const HandPose& pose,
                               const GraspTrialOptions& options, SceneState* state) {
  const auto start = std::chrono::steady_clock::now();
  GraspTrialResult result;
  const auto& model = *scene.world().robots.at(hand).model;
  state->world = scene.initial_state();
  auto& robot = state->world.robots[hand];
  robot.dof_values = pose.dofs ? *pose.dofs : OpenDofValues(model);
  for (size_t i = 0; i < model.dofs.size(); ++i)
    if (!robot.breakaway[i].empty())
      std::fill(robot.breakaway[i].begin(), robot.breakaway[i].end(), std::nullopt);
  auto finish = [&](std::string error) {
    result.error = std::move(error);
    result.ok = result.error.empty();
    result.dof_values = state->world.robots[hand].dof_values;
    result.joint_values = multibody::CalcJointValues(model, state->world.robots[hand]);
    result.breakaway = state->world.robots[hand].breakaway;
    result.X_WPalm = state->poses.robots[hand].X_WPalm;
    result.X_WCollisionBody = state->X_WBody;
    if (result.ok && options.evaluate_quality) {
      const auto t = std::chrono::steady_clock::now();
      options.evaluate_quality(scene, &result);
      result.quality_ms = MillisecondsSince(t);
    }
    result.total_ms = MillisecondsSince(start);
    return result;
  };
  if (robot.dof_values.size() != model.dofs.size())
    return finish("hand " + model.name + " has " + std::to_string(model.dofs.size()) +
                  " DOFs, the pose gives " + std::to_string(robot.dof_values.size()));
  for (size_t i = 0; i < model.dofs.size(); ++i) {
    const auto& dof = model.dofs[i];
    const double v = robot.dof_values[i];
    if (!(v >= dof.min_value - 1e-9 && v <= dof.max_value + 1e-9))
      return finish("DOF " + std::to_string(i) + " value " + std::to_string(v) +
                    " is outside its range [" + std::to_string(dof.min_value) + ", " +
                    std::to_string(dof.max_value) + "]");
  }
  // A mounted hand is put there by its parent's inverse kinematics (the parent alone, as a
  // move of the hand would).
  const multibody::BaseMoveResult placed =
      multibody::SetRobotBasePose(scene.world(), &state->world, hand, pose.X_WPalm);
  if (!placed.moved) return finish(placed.reason);
  UpdatePoses(scene, state);
  state->contacts.clear();
  const int n = scene.collision().body_count();
  std::vector<bool> carried(n, false);
  for (int b : scene.carried_bodies(hand)) carried[b] = true;
  // What the placement moved: the hand, and the arm that carries it.
  const auto carriers = multibody::CalcCarriers(scene.world(), hand);
  std::vector<bool> moved(n, false);
  for (int b : scene.carried_bodies(carriers.empty() ? hand : carriers.front().robot))
    moved[b] = true;
  for (const auto& [a, b] : FindCollisions(scene, *state)) {
    if (!(moved[a] || moved[b]) || (carried[a] && carried[b])) continue;
    const int mover = carried[a] ? a : carried[b] ? b : moved[a] ? a : b;
    const int other = mover == a ? b : a;
    if (carried[mover])
      return finish("the hand starts in collision with " + scene.collision().name(other));
    return finish("the arm that carries the hand starts in collision: " +
                  scene.collision().name(mover) + " with " + scene.collision().name(other));
  }
  FindAllContacts(scene, state);

  if (options.approach_distance > 0) {
    const auto t = std::chrono::steady_clock::now();
    const auto approach =
        ApproachToContact(scene, state, hand, options.approach_distance, options.motion);
    result.approach_ms = MillisecondsSince(t);
    result.approach = approach.status;
    result.distance_queries += approach.distance_queries;
    if (Failed(approach.status)) return finish("approach: " + approach.message);
  }
  const auto t = std::chrono::steady_clock::now();
  const auto grasp = AutoGrasp(scene, state, hand, 1, options.motion);
  result.autograsp_ms = MillisecondsSince(t);
  result.grasp = grasp.status;
  result.distance_queries += grasp.distance_queries;
  if (Failed(grasp.status)) return finish("auto-grasp: " + grasp.message);
  const int object_body = scene.world_body(object);
  for (const auto& contact : state->contacts)
    if (contact.body == object_body && carried[contact.other])
      result.object_contacts.push_back(contact);
  return finish(result.object_contacts.empty() ? "missed the object" : "");
}

std::vector<GraspTrialResult> RunGraspBatch(const Scene& scene, int hand, int object,
                                            const std::vector<HandPose>& poses,
                                            const GraspTrialOptions& options, int threads,
                                            const std::function<void(int done)>& progress) {
  std::vector<GraspTrialResult> results(poses.size());
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::max(1, std::min<int>(threads, static_cast<int>(poses.size())));
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  auto work = [&] {
    SceneState state = MakeSceneState(scene, scene.initial_state());
    for (size_t i = next++; i < poses.size(); i = next++) {
      results[i] = RunGraspTrial(scene, hand, object, poses[i], options, &state);
      const int finished = ++done;
      if (progress) progress(finished);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& thread : pool) thread.join();
  return results;
}

}  // namespace graspsim::motion
