#include <algorithm>
#include <cmath>
#include <limits>

#include "motion/internal_advancement.h"

namespace graspsim::motion::internal {
namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

Advancer::Advancer(const Scene& scene, SceneState* state, std::vector<std::pair<int, int>> pairs,
                   const MotionOptions& options)
    : scene_(scene), state_(state), threshold_(scene.contact_threshold()), options_(options) {
  const auto& model = scene.collision();
  const auto& X = state->X_WBody;
  pairs_.reserve(pairs.size());
  for (const auto& [a, b] : pairs) {
    Pair p;
    p.a = a;
    p.b = b;
    p.lower = collision::CalcRootDistanceBound(model.geometry(a), X[a], model.geometry(b), X[b]);
    p.upper = kInfinity;
    p.reference = kInfinity;
    pairs_.push_back(p);
  }
  for (auto& p : pairs_)  // pairs near enough to touch now need their true distance
    if (p.lower <= threshold_) Query(&p, 0);
  SetSpeeds(0, std::vector<double>(pairs_.size(), 0.0));
}

void Advancer::Query(Pair* p, double s) {
  const auto& model = scene_.collision();
  const auto& X = state_->X_WBody;
  // Far pairs need only a rough bound: their steps are long anyway.
  const double relative_error = p->exact && p->upper > 20 * threshold_ ? 4 * options_.relative_error
                                                                       : options_.relative_error;
  auto bound = collision::CalcDistanceBound(model.geometry(p->a), X[p->a], model.geometry(p->b),
                                            X[p->b], relative_error, p->hint_a, p->hint_b);
  // Within the threshold, decisions (touching, coming closer) need the true distance.
  if (relative_error > 0 && bound.lower <= threshold_)
    bound = collision::CalcDistanceBound(model.geometry(p->a), X[p->a], model.geometry(p->b),
                                         X[p->b], 0.0, bound.triangle_a, bound.triangle_b);
  p->hint_a = bound.triangle_a;
  p->hint_b = bound.triangle_b;
  ++queries_;
  p->lower = bound.lower;
  p->upper = bound.upper;
  p->s_query = s;
  p->exact = true;
  if (p->upper > threshold_) p->reference = kInfinity;  // apart again: a new touch is a contact
}

void Advancer::SetSpeeds(double s, const std::vector<double>& speeds) {
  for (size_t i = 0; i < pairs_.size(); ++i) {
    Pair& p = pairs_[i];
    const bool fresh = p.exact && p.s_query == s;
    p.lower = std::max(0.0, LowerAt(p, s));
    p.s_query = s;
    p.exact = fresh;
    p.speed = speeds[i];
    // A pair that touches now may approach only to half its distance per step, and only
    // coming closer than it is now counts as a new contact.
    if (fresh) p.reference = p.upper;
    p.floor = std::min(threshold_ / 4, p.lower / 2);
  }
}

Advancer::Outcome Advancer::Advance(double s, double s_end,
                                    const std::function<void(double)>& set_pose) {
  while (true) {
    int limiting = -1;
    double best_step = kInfinity;
    for (size_t i = 0; i < pairs_.size(); ++i) {
      const Pair& p = pairs_[i];
      if (p.speed <= 0) continue;
      const double step = (LowerAt(p, s) - p.floor) / p.speed;
      if (step < best_step) {
        best_step = step;
        limiting = static_cast<int>(i);
      }
    }
    if (limiting < 0) {
      if (s != s_end) set_pose(s_end);
      return {s_end, false, false, -1};
    }
    Pair& p = pairs_[limiting];
    if (!p.exact || p.s_query != s) {
      Query(&p, s);
      if (p.upper <= 0) return {s, true, false, limiting};  // unsound bounds; stop safely
      continue;
    }
    const bool closer_than_before = p.upper < p.reference - 1e-2 * threshold_;
    if (p.upper <= threshold_ / 2 && closer_than_before) return {s, true, false, limiting};
    if (best_step <= 0) return {s, true, false, limiting};  // a touching pair edging closer
    if (++steps_ > options_.max_steps) return {s, false, true, -1};
    const double next = std::min(s + best_step, s_end);
    set_pose(next);
    s = next;
    if (s >= s_end) return {s_end, false, false, -1};
  }
}

std::vector<int> Advancer::TouchingPairs(double s) {
  std::vector<int> touching;
  for (size_t i = 0; i < pairs_.size(); ++i) {
    Pair& p = pairs_[i];
    if (LowerAt(p, s) > threshold_) continue;
    if (!p.exact || p.s_query != s) Query(&p, s);
    if (p.upper <= threshold_ && p.upper > 0) touching.push_back(static_cast<int>(i));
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
