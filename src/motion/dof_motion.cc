// DOF motion to contact (reference §6.2) and auto-grasp (§6.3), continuous in time: every DOF
// moves at its own rate, joints stop as contacts of their chain prevent the motion, and the
// path advances from event to event (a DOF reaching its target, a new contact, a clutch
// re-engaging) by conservative advancement.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "motion/internal_advancement.h"

namespace graspsim::motion {
namespace {

using math::Vector3;
using multibody::DofType;
using multibody::JointType;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Bits of a stopped joint: the directions it may no longer move in.
constexpr int kStoppedUp = 1, kStoppedDown = 2;
int StopBit(double rate) { return rate > 0 ? kStoppedUp : kStoppedDown; }

class DofMotion {
 public:
  DofMotion(const Scene& scene, SceneState* state, int robot, const MotionOptions& options)
      : scene_(scene),
        state_(state),
        robot_(robot),
        model_(*scene.world().robots[robot].model),
        options_(options) {}

  MotionResult Run(const std::vector<double>& targets, const std::vector<double>& rates);

 private:
  multibody::RobotState& robot_state() { return state_->world.robots[robot_]; }
  void SetUp(const std::vector<double>& targets, const std::vector<double>& rates);
  void ComputeJointRates();
  bool ApplyContactStops(int event_pair);
  bool StopChainAt(int chain, int link);
  std::vector<collision::PointSpeedBound> BodySpeeds();
  double NextEventTime() const;
  void Place(double s);
  void Commit(double s);
  void CalcJointFrames();

  const Scene& scene_;
  SceneState* state_;
  const int robot_;
  const multibody::RobotModel& model_;
  const MotionOptions options_;

  std::vector<double> target_, dof_rate_;  // requested (signed) rates, 0 when frozen
  std::vector<double> effective_rate_;     // after stops
  std::vector<double> value_at_;           // DOF values at s_
  double s_ = 0;
  std::vector<std::vector<int>> stopped_;                // [chain][joint] bits
  std::vector<std::vector<double>> q_rate_;              // [chain][joint]
  std::vector<std::vector<Vector3>> axis_W_, origin_W_;  // frame before each joint
  std::vector<bool> body_moving_;                        // per collision body
  std::vector<int> body_chain_, body_link_;              // link bodies of this robot
  std::vector<bool> carried_by_end_;  // bodies of robots mounted on a chain end (body_chain_ = it)
  std::vector<bool> moving_candidate_;
  std::unique_ptr<internal::Advancer> advancer_;
};

void DofMotion::SetUp(const std::vector<double>& targets, const std::vector<double>& rates) {
  const auto& dofs = model_.dofs;
  auto& rs = robot_state();
  target_.resize(dofs.size());
  dof_rate_.assign(dofs.size(), 0);
  for (size_t i = 0; i < dofs.size(); ++i) {
    target_[i] = std::clamp(targets[i], dofs[i].min_value, dofs[i].max_value);
    const double gap = target_[i] - rs.dof_values[i];
    if (std::abs(gap) > 1e-12 && rates[i] != 0)
      dof_rate_[i] = std::copysign(std::abs(rates[i]), gap);
    // Breakaway and compliant DOFs hold per-joint overrides.
    if (dofs[i].type != DofType::kRigid && rs.breakaway[i].empty())
      rs.breakaway[i].assign(dofs[i].joints.size(), std::nullopt);
  }
  value_at_ = rs.dof_values;
  stopped_.resize(model_.chains.size());
  q_rate_.resize(model_.chains.size());
  for (size_t c = 0; c < model_.chains.size(); ++c) {
    stopped_[c].assign(model_.chains[c].joints.size(), 0);
    q_rate_[c].assign(model_.chains[c].joints.size(), 0);
  }
  const int n = scene_.collision().body_count();
  body_chain_.assign(n, -1);
  body_link_.assign(n, -1);
  carried_by_end_.assign(n, false);
  moving_candidate_.assign(n, false);
  for (size_t c = 0; c < model_.chains.size(); ++c) {
    for (size_t l = 0; l < model_.chains[c].links.size(); ++l) {
      const int b = scene_.link_body(robot_, static_cast<int>(c), static_cast<int>(l));
      if (b < 0) continue;
      body_chain_[b] = static_cast<int>(c);
      body_link_[b] = static_cast<int>(l);
      moving_candidate_[b] = true;
    }
  }
  const auto& world = scene_.world();
  for (size_t k = 0; k < world.connections.size(); ++k) {
    const auto& connection = world.connections[k];
    if (connection.parent_robot != robot_) continue;
    const int mount = scene_.collision().FindBody(
        {collision::BodyRef::Kind::kMount, static_cast<int>(k), -1, -1});
    auto carry = [&](int b) {
      if (b < 0) return;
      body_chain_[b] = connection.parent_chain;
      body_link_[b] = static_cast<int>(model_.chains[connection.parent_chain].links.size()) - 1;
      carried_by_end_[b] = true;
      moving_candidate_[b] = true;
    };
    carry(mount);
    for (int b : scene_.carried_bodies(connection.child_robot)) carry(b);
  }
  advancer_ = std::make_unique<internal::Advancer>(
      scene_, state_, internal::PairsWithMoving(scene_, moving_candidate_, false), options_);
}

// Joint rates from the DOF rates, honouring stops (reference §6.2): a rigid DOF moves only if
// none of its joints is stopped; a breakaway DOF moves its free joints (a stopped one breaks
// away and stays), but not at all in the negative direction once any joint is stopped; a
// compliant DOF stops joint by joint.
void DofMotion::ComputeJointRates() {
  auto& rs = robot_state();
  effective_rate_.assign(model_.dofs.size(), 0);
  for (auto& chain : q_rate_) std::fill(chain.begin(), chain.end(), 0.0);
  for (size_t i = 0; i < model_.dofs.size(); ++i) {
    const auto& dof = model_.dofs[i];
    const double rate = dof_rate_[i];
    if (rate == 0) continue;
    bool any_stopped = false, any_free = false;
    for (size_t k = 0; k < dof.joints.size(); ++k) {
      const auto& ref = dof.joints[k];
      const bool stopped = stopped_[ref.chain][ref.joint] & StopBit(dof.static_ratios[k] * rate);
      const bool held = dof.type != DofType::kRigid && rs.breakaway[i][k].has_value();
      any_stopped |= stopped;
      any_free |= !stopped && !held;
    }
    if (dof.type == DofType::kRigid && any_stopped) continue;
    if (dof.type == DofType::kBreakaway && rate < 0 && any_stopped) continue;
    if (!any_free && dof.type != DofType::kRigid) continue;
    effective_rate_[i] = rate;
    for (size_t k = 0; k < dof.joints.size(); ++k) {
      const auto& ref = dof.joints[k];
      const double q_rate = dof.static_ratios[k] * rate;
      if (dof.type != DofType::kRigid) {
        if (stopped_[ref.chain][ref.joint] & StopBit(q_rate)) {
          // The clutch slips: the joint stays where it is while the DOF goes on.
          if (!rs.breakaway[i][k]) rs.breakaway[i][k] = dof.static_ratios[k] * rs.dof_values[i];
          continue;
        }
        if (rs.breakaway[i][k]) continue;  // held until the DOF comes back to it
      }
      q_rate_[ref.chain][ref.joint] = q_rate;
    }
  }
}

void DofMotion::CalcJointFrames() {
  const auto q = multibody::CalcJointValues(model_, robot_state());
  const auto& X_WPalm = state_->poses.robots[robot_].X_WPalm;
  axis_W_.resize(model_.chains.size());
  origin_W_.resize(model_.chains.size());
  for (size_t c = 0; c < model_.chains.size(); ++c) {
    const auto& chain = model_.chains[c];
    math::RigidTransform X = X_WPalm * chain.X_PalmBase;
    axis_W_[c].resize(chain.joints.size());
    origin_W_[c].resize(chain.joints.size());
    for (size_t j = 0; j < chain.joints.size(); ++j) {
      axis_W_[c][j] = X.linear().col(2);
      origin_W_[c][j] = X.translation();
      X = X * chain.joints[j].CalcTransform(q[c][j]);
    }
  }
}

// Returns whether a joint gained a stop.
bool DofMotion::StopChainAt(int chain, int link) {
  bool added = false;
  for (int j = model_.chains[chain].links[link].last_joint; j >= 0; --j) {
    if (q_rate_[chain][j] == 0) continue;
    const int bit = StopBit(q_rate_[chain][j]);
    added |= (stopped_[chain][j] & bit) == 0;
    stopped_[chain][j] |= bit;
  }
  return added;
}

// Stops the chains whose links a contact holds back: a link touching the body of the event
// pair, or any contact its motion would push into (the contact "prevents" the motion).
// Returns whether any stop was added.
bool DofMotion::ApplyContactStops(int event_pair) {
  bool changed = false;
  if (event_pair >= 0) {
    const auto [a, b] = advancer_->pair(event_pair);
    for (int body : {a, b})
      if (body_chain_[body] >= 0 && body_moving_[body])
        changed |= StopChainAt(body_chain_[body], body_link_[body]);
  }
  for (int pass = 0; pass < 100; ++pass) {
    ComputeJointRates();
    CalcJointFrames();
    bool stopped_any = false;
    for (const auto& contact : state_->contacts) {
      const int chain = body_chain_[contact.body];
      if (chain < 0) continue;
      const int last = model_.chains[chain].links[body_link_[contact.body]].last_joint;
      Vector3 v = Vector3::Zero();
      for (int j = 0; j <= last; ++j) {
        const double rate = q_rate_[chain][j];
        if (rate == 0) continue;
        v += model_.chains[chain].joints[j].type == JointType::kRevolute
                 ? rate * axis_W_[chain][j].cross(contact.p_W - origin_W_[chain][j])
                 : rate * axis_W_[chain][j];
      }
      if (v.dot(contact.nhat_W) < -1e-9)
        stopped_any |= StopChainAt(chain, body_link_[contact.body]);
    }
    if (!stopped_any) break;
    changed = true;
  }
  return changed;
}

// Point-speed bounds per unit time from the joint rates: each moving joint of a link's chain
// contributes its rate times the link's reach from that joint (Scene::joint_motions); bodies of
// robots mounted on a chain's end ride on its last link.
std::vector<collision::PointSpeedBound> DofMotion::BodySpeeds() {
  const int n = scene_.collision().body_count();
  std::vector<collision::PointSpeedBound> speeds(n);
  body_moving_.assign(n, false);
  for (int b = 0; b < n; ++b) {
    const int c = body_chain_[b];
    if (c < 0) continue;
    const int l = body_link_[b];
    math::RigidTransform X_BLink = math::RigidTransform::Identity();
    if (carried_by_end_[b])
      X_BLink = state_->X_WBody[b].inverse() * state_->poses.robots[robot_].X_WLink[c][l];
    const auto& motions = scene_.joint_motions(robot_, c, l);
    auto& speed = speeds[b];
    int sliding_joints = 0;
    for (size_t j = 0; j < motions.size(); ++j) {
      const double rate = std::abs(q_rate_[c][j]);
      if (motions[j].prismatic) {
        speed.linear += rate;
        if (rate > 0) ++sliding_joints;
        // Only the last joint's sliding direction is fixed in the link.
        if (rate > 0 && j + 1 == motions.size())
          speed.linear_direction = X_BLink.linear() * motions[j].rotation.axis_B;
        continue;
      }
      speed.angular_speed += rate;
      auto rotation = motions[j].rotation;
      rotation.rate = rate;
      rotation.point_B = X_BLink * rotation.point_B;
      rotation.axis_B = X_BLink.linear() * rotation.axis_B;
      speed.rotations.push_back(rotation);
    }
    if (sliding_joints != 1) speed.linear_direction.setZero();
    body_moving_[b] = speed.moves();
  }
  return speeds;
}

double DofMotion::NextEventTime() const {
  double dt = kInfinity;
  const auto& rs = state_->world.robots[robot_];
  for (size_t i = 0; i < model_.dofs.size(); ++i) {
    const double rate = effective_rate_[i];
    if (rate == 0) continue;
    dt = std::min(dt, (target_[i] - value_at_[i]) / rate);
    if (model_.dofs[i].type == DofType::kRigid) continue;
    // A held joint re-engages when the DOF comes back to its value.
    for (size_t k = 0; k < model_.dofs[i].joints.size(); ++k) {
      const auto& held = rs.breakaway[i][k];
      const double ratio = model_.dofs[i].static_ratios[k];
      if (!held || ratio == 0 || rate > 0) continue;
      const double t = (*held / ratio - value_at_[i]) / rate;
      if (t > 0) dt = std::min(dt, t);
    }
  }
  return std::max(0.0, dt);
}

void DofMotion::Place(double s) {
  auto& rs = robot_state();
  for (size_t i = 0; i < model_.dofs.size(); ++i) {
    const double v = value_at_[i] + effective_rate_[i] * (s - s_);
    rs.dof_values[i] = effective_rate_[i] > 0 ? std::min(v, target_[i]) : std::max(v, target_[i]);
    if (effective_rate_[i] == 0) rs.dof_values[i] = value_at_[i];
  }
  UpdatePoses(scene_, state_);
}

void DofMotion::Commit(double s) {
  Place(s);
  auto& rs = robot_state();
  for (size_t i = 0; i < model_.dofs.size(); ++i) {
    if (effective_rate_[i] != 0 && std::abs(rs.dof_values[i] - target_[i]) <= 1e-12) {
      rs.dof_values[i] = target_[i];
      dof_rate_[i] = 0;
    }
    if (model_.dofs[i].type == DofType::kRigid) continue;
    for (size_t k = 0; k < model_.dofs[i].joints.size(); ++k) {
      auto& held = rs.breakaway[i][k];
      const double ratio = model_.dofs[i].static_ratios[k];
      if (!held || ratio == 0) continue;
      // Back on the coupling once the DOF has come down to the held joint (within 1e-5, as
      // GraspIt!'s clutch re-engages).
      const double lag = (ratio * rs.dof_values[i] - *held) * std::copysign(1.0, ratio);
      if (effective_rate_[i] < 0 && lag <= 1e-5 * std::abs(ratio)) held.reset();
    }
  }
  value_at_ = rs.dof_values;
  s_ = s;
}

MotionResult DofMotion::Run(const std::vector<double>& targets, const std::vector<double>& rates) {
  MotionResult result;
  SetUp(targets, rates);
  if (advancer_->AnyColliding()) {
    result.status = MotionStatus::kStartsInCollision;
    result.fraction = 0;
    result.message = "robot " + model_.name + " interpenetrates another body before moving";
    return result;
  }
  bool contact_made = false, failsafe = false;
  int event_pair = -1;
  for (int event = 0; event < options_.max_steps; ++event) {
    ApplyContactStops(event_pair);
    event_pair = -1;
    const auto speeds = BodySpeeds();
    const bool any_moving = std::any_of(effective_rate_.begin(), effective_rate_.end(),
                                        [](double r) { return r != 0; });
    if (!any_moving) break;
    advancer_->SetSpeeds(s_, speeds);
    const double s_end = s_ + NextEventTime();
    const auto outcome = advancer_->Advance(s_, s_end, [&](double s) { Place(s); });
    Commit(outcome.s);
    if (outcome.failsafe) {
      failsafe = true;
      break;
    }
    if (outcome.contact) {
      contact_made = true;
      event_pair = outcome.pair;
      internal::RefreshContacts(scene_, state_, advancer_.get(), s_, options_);
    }
  }
  internal::RefreshContacts(scene_, state_, advancer_.get(), s_, options_);
  result.distance_queries = advancer_->queries();
  result.steps = advancer_->steps();
  result.fraction = 1;
  if (failsafe) {
    result.status = MotionStatus::kFailsafe;
    result.message = "gave up after " + std::to_string(options_.max_steps) + " steps";
  } else {
    result.status = contact_made ? MotionStatus::kContact : MotionStatus::kReached;
  }
  return result;
}

}  // namespace

MotionResult MoveDofsToContact(const Scene& scene, SceneState* state, int robot,
                               const std::vector<double>& targets, const std::vector<double>& rates,
                               const MotionOptions& options) {
  if (robot < 0 || robot >= static_cast<int>(scene.world().robots.size()))
    return {MotionStatus::kRefused, 0, "no robot " + std::to_string(robot), 0, 0};
  const auto& model = *scene.world().robots[robot].model;
  if (targets.size() != model.dofs.size() || rates.size() != model.dofs.size())
    return {MotionStatus::kRefused, 0,
            "robot " + model.name + " has " + std::to_string(model.dofs.size()) + " DOFs, got " +
                std::to_string(targets.size()) + " targets and " + std::to_string(rates.size()) +
                " rates",
            0, 0};
  for (size_t i = 0; i < targets.size(); ++i)
    if (!std::isfinite(targets[i]) || !std::isfinite(rates[i]))
      return {MotionStatus::kRefused, 0, "DOF " + std::to_string(i) + ": target or rate not finite",
              0, 0};
  return DofMotion(scene, state, robot, options).Run(targets, rates);
}

MotionResult AutoGrasp(const Scene& scene, SceneState* state, int robot, double speed_factor,
                       const MotionOptions& options) {
  if (robot < 0 || robot >= static_cast<int>(scene.world().robots.size()))
    return {MotionStatus::kRefused, 0, "no robot " + std::to_string(robot), 0, 0};
  const auto& model = *scene.world().robots[robot].model;
  std::vector<double> targets, rates;
  for (const auto& dof : model.dofs) {
    const double velocity = dof.default_velocity * speed_factor;
    targets.push_back(velocity >= 0 ? dof.max_value : dof.min_value);
    rates.push_back(std::abs(velocity));
  }
  return MoveDofsToContact(scene, state, robot, targets, rates, options);
}

MotionResult AutoOpen(const Scene& scene, SceneState* state, int robot,
                      const MotionOptions& options) {
  return AutoGrasp(scene, state, robot, -1, options);
}

}  // namespace graspsim::motion
