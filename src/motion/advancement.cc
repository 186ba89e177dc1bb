#include <algorithm>
#include <cmath>
#include <limits>

#include "motion/internal_advancement.h"

namespace graspsim::motion::internal {
namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Whether `now` lets some point move faster than `before` did (then old certificates lapse).
bool Exceeds(const collision::PointSpeedBound& now, const collision::PointSpeedBound& before) {
  if (now.linear > before.linear || now.rotations.size() != before.rotations.size()) return true;
  for (size_t i = 0; i < now.rotations.size(); ++i) {
    const auto &x = now.rotations[i], &y = before.rotations[i];
    if (x.rate > y.rate || x.point_B != y.point_B || x.axis_B != y.axis_B ||
        x.about_axis != y.about_axis || x.slack != y.slack)
      return true;
  }
  return false;
}

}  // namespace

Advancer::Advancer(const Scene& scene, SceneState* state, std::vector<std::pair<int, int>> pairs,
                   const MotionOptions& options)
    : scene_(scene),
      state_(state),
      speeds_(scene.collision().body_count()),
      threshold_(scene.contact_threshold()),
      options_(options) {
  pairs_.reserve(pairs.size());
  for (const auto& [a, b] : pairs) {
    Pair p;
    p.a = a;
    p.b = b;
    p.reference = kInfinity;
    p.floor = threshold_ / 4;
    p.touching = Within(p, threshold_);
    pairs_.push_back(p);
  }
}

double Advancer::ExactDistance(Pair* p) {
  const auto& model = scene_.collision();
  const auto& X = state_->X_WBody;
  const auto bound = collision::CalcDistanceBound(
      model.geometry(p->a), X[p->a], model.geometry(p->b), X[p->b], 0.0, p->hint_a, p->hint_b);
  ++queries_;
  p->hint_a = bound.triangle_a;
  p->hint_b = bound.triangle_b;
  return bound.upper;
}

bool Advancer::Within(const Pair& p, double distance) const {
  const auto& model = scene_.collision();
  const auto& X = state_->X_WBody;
  return collision::AreWithin(model.geometry(p.a), X[p.a], model.geometry(p.b), X[p.b], distance);
}

void Advancer::CertifyByRoots(Pair* p, double s) {
  const auto& model = scene_.collision();
  const auto& X = state_->X_WBody;
  const auto &va = speeds_[p->a], &vb = speeds_[p->b];
  const double speed = va.SpeedOfBall(math::Vector3::Zero(), scene_.mesh_radius(p->a)) +
                       vb.SpeedOfBall(math::Vector3::Zero(), scene_.mesh_radius(p->b));
  const double d = collision::CalcRootDistanceBound(model.geometry(p->a), X[p->a],
                                                    model.geometry(p->b), X[p->b]);
  p->certified_until = speed > 0 ? s + std::max(0.0, d - p->floor) / speed : kInfinity;
  p->refined = false;
}

void Advancer::Query(Pair* p, double s) {
  const auto& model = scene_.collision();
  const auto& X = state_->X_WBody;
  // Far pairs need only a rough certificate: their steps are long anyway.
  const double relative_error = p->refined && p->distance > 20 * threshold_
                                    ? 2 * options_.relative_error
                                    : options_.relative_error;
  const auto bound = collision::CalcAdvanceBound(model.geometry(p->a), X[p->a], speeds_[p->a],
                                                 model.geometry(p->b), X[p->b], speeds_[p->b],
                                                 p->floor, relative_error, p->hint_a, p->hint_b);
  ++queries_;
  p->hint_a = bound.triangle_a;
  p->hint_b = bound.triangle_b;
  p->certified_until = s + bound.step;
  p->refined = true;
  p->s_query = s;
  p->distance = bound.distance;
}

void Advancer::SetSpeeds(double s, std::vector<collision::PointSpeedBound> speeds) {
  std::vector<bool> faster(speeds.size());
  for (size_t b = 0; b < speeds.size(); ++b) faster[b] = Exceeds(speeds[b], speeds_[b]);
  speeds_ = std::move(speeds);
  for (auto& p : pairs_) {
    const bool now_moving = speeds_[p.a].moves() || speeds_[p.b].moves();
    if (!p.touching) {
      p.reference = kInfinity;
      p.floor = threshold_ / 4;
    } else if (now_moving && std::isinf(p.reference)) {
      // Touching as it starts to move: it may approach only to half its distance, and only
      // coming closer than it is now counts as a new contact.
      p.reference = ExactDistance(&p);
      p.floor = std::min(threshold_ / 4, p.reference / 2);
    }
    if (!now_moving) {
      p.certified_until = kInfinity;
    } else if (faster[p.a] || faster[p.b] || std::isinf(p.certified_until)) {
      CertifyByRoots(&p, s);
    }
  }
}

Advancer::Outcome Advancer::Advance(double s, double s_end,
                                    const std::function<void(double)>& set_pose) {
  while (true) {
    int limiting = -1;
    double until = kInfinity;
    for (size_t i = 0; i < pairs_.size(); ++i)
      if (pairs_[i].certified_until < until) {
        until = pairs_[i].certified_until;
        limiting = static_cast<int>(i);
      }
    if (limiting < 0 || until >= s_end) {
      if (s != s_end) set_pose(s_end);
      return {s_end, false, false, -1};
    }
    if (until > s) {  // every pair is safe up to there: go, and re-query the one that lapses
      if (++steps_ > options_.max_steps) return {s, false, true, -1};
      set_pose(until);
      s = until;
      continue;
    }
    Pair& p = pairs_[limiting];
    Query(&p, s);
    if (p.distance <= 0) return {s, true, false, limiting};  // unsound bounds; stop safely
    if (p.distance <= threshold_) {
      bool contact;
      if (std::isfinite(p.reference)) {
        const double d = ExactDistance(&p);
        contact = d <= threshold_ / 2 && d < p.reference - 1e-2 * threshold_;
      } else {
        contact = p.distance <= threshold_ / 2 || Within(p, threshold_ / 2);
      }
      if (contact) return {s, true, false, limiting};
    } else if (p.touching) {
      p.touching = false;  // apart again: a new touch is a contact
      p.reference = kInfinity;
    }
    if (p.certified_until <= s) return {s, true, false, limiting};  // edging closer
  }
}

std::vector<int> Advancer::TouchingPairs(double s) {
  std::vector<int> touching;
  for (size_t i = 0; i < pairs_.size(); ++i) {
    Pair& p = pairs_[i];
    p.touching = (p.refined && p.s_query == s && p.distance <= threshold_) || Within(p, threshold_);
    if (p.touching) touching.push_back(static_cast<int>(i));
  }
  return touching;
}

bool Advancer::AnyColliding() {
  const auto& model = scene_.collision();
  const auto& X = state_->X_WBody;
  for (const auto& p : pairs_)
    if (collision::CalcCollision(model.geometry(p.a), X[p.a], model.geometry(p.b), X[p.b]))
      return true;
  return false;
}

std::vector<std::pair<int, int>> PairsWithMoving(const Scene& scene,
                                                 const std::vector<bool>& moving,
                                                 bool rigid_group) {
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [a, b] : scene.collision().candidate_pairs()) {
    if (!moving[a] && !moving[b]) continue;
    if (rigid_group && moving[a] && moving[b]) continue;
    pairs.emplace_back(a, b);
  }
  return pairs;
}

void RefreshContacts(const Scene& scene, SceneState* state, Advancer* advancer, double s,
                     const MotionOptions& options) {
  const int n = scene.collision().body_count();
  std::vector<bool> watched(static_cast<size_t>(n) * n, false);
  for (int i = 0; i < advancer->pair_count(); ++i) {
    const auto [a, b] = advancer->pair(i);
    watched[a * n + b] = watched[b * n + a] = true;
  }
  auto& contacts = state->contacts;
  contacts.erase(
      std::remove_if(contacts.begin(), contacts.end(),
                     [&](const collision::Contact& c) { return watched[c.body * n + c.other]; }),
      contacts.end());
  for (int i : advancer->TouchingPairs(s)) {
    const auto [a, b] = advancer->pair(i);
    for (auto& contact :
         collision::FindContacts(scene.collision(), a, b, state->X_WBody, scene.world().materials,
                                 {scene.contact_threshold(), options.friction_edges})) {
      contacts.push_back(collision::MateOf(contact, state->X_WBody[b]));
      contacts.push_back(std::move(contact));
    }
  }
}

}  // namespace graspsim::motion::internal
