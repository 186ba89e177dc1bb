// Conservative advancement along a one-parameter path s: each watched pair is certified free of
// contact up to some s; the path advances to the smallest certificate, and only the pair that
// limits it is queried again (CalcAdvanceBound, with per-box speed bounds).
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "graspsim/motion/motion.h"

namespace graspsim::motion::internal {

class Advancer {
 public:
  /// `pairs` of collision bodies to watch; poses are read from state->X_WBody at s = 0.
  Advancer(const Scene& scene, SceneState* state, std::vector<std::pair<int, int>> pairs,
           const MotionOptions& options);

  int pair_count() const { return static_cast<int>(pairs_.size()); }
  std::pair<int, int> pair(int i) const { return {pairs_[i].a, pairs_[i].b}; }

  /// From s on, the points of collision body b move no faster than speeds[b] (per unit of s;
  /// one per body, empty for bodies at rest). Pairs touching now may move apart or slide, but a
  /// touching pair that comes closer stops the advance.
  void SetSpeeds(double s, std::vector<collision::PointSpeedBound> speeds);

  struct Outcome {
    double s = 0;
    bool contact = false;   ///< a pair came within half the contact threshold
    bool failsafe = false;  ///< too many steps
    int pair = -1;          ///< the pair that made contact
  };
  /// Advances from s toward s_end; set_pose(s) must place the moving bodies in state->X_WBody.
  Outcome Advance(double s, double s_end, const std::function<void(double)>& set_pose);

  /// Pairs closer than the contact threshold at s (the current poses).
  std::vector<int> TouchingPairs(double s);
  /// Whether any watched pair interpenetrates at the current poses (exact).
  bool AnyColliding();

  int queries() const { return queries_; }
  int steps() const { return steps_; }

 private:
  struct Pair {
    int a = 0, b = 0;
    double certified_until = 0;  // s up to which the pair cannot come within `floor`
    bool refined = false;        // certified by a full query at s_query (else by root boxes)
    double s_query = -1;
    double distance = 0;    // of the closest triangle pair met at s_query (≥ the true distance)
    bool touching = false;  // within the threshold when last looked at
    double floor = 0;       // distance the pair may shrink to
    // True distance when it was touching and started to move: it may only move apart or slide,
    // and coming closer than this is a new contact.
    double reference = 0;
    int hint_a = -1, hint_b = -1;  // closest triangles at the last query
  };
  void Query(Pair* p, double s);
  void CertifyByRoots(Pair* p, double s);
  double ExactDistance(Pair* p);
  bool Within(const Pair& p, double distance) const;

  const Scene& scene_;
  SceneState* state_;
  std::vector<Pair> pairs_;
  std::vector<collision::PointSpeedBound> speeds_;
  double threshold_;
  MotionOptions options_;
  int queries_ = 0;
  int steps_ = 0;
};

/// Candidate pairs of the scene with at least one body in `moving`; with `rigid_group`, pairs
/// whose bodies both move are left out (they move together).
std::vector<std::pair<int, int>> PairsWithMoving(const Scene& scene,
                                                 const std::vector<bool>& moving, bool rigid_group);

/// Replaces the state's contacts of the advancer's pairs by those touching now.
void RefreshContacts(const Scene& scene, SceneState* state, Advancer* advancer, double s,
                     const MotionOptions& options);

}  // namespace graspsim::motion::internal
