// Conservative advancement along a one-parameter path: each candidate pair keeps a lower bound on
// its distance and a bound on how fast the path parameter s can close it; the path advances by
// the largest step no pair can use up, re-querying only the pair that limits the step.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "graspsim/motion/motion.h"

namespace graspsim::motion::internal {

class Advancer {
 public:
  /// `pairs` of collision bodies to watch; poses are read from state->X_WBody.
  Advancer(const Scene& scene, SceneState* state, std::vector<std::pair<int, int>> pairs,
           const MotionOptions& options);

  int pair_count() const { return static_cast<int>(pairs_.size()); }
  std::pair<int, int> pair(int i) const { return {pairs_[i].a, pairs_[i].b}; }

  /// From s on, pair i's distance shrinks by at most speeds[i] per unit of s. Pairs touching now
  /// may move apart or slide, but a touching pair that comes closer stops the advance.
  void SetSpeeds(double s, const std::vector<double>& speeds);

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
    double lower = 0;  // lower bound on the distance at s_query
    double upper = 0;  // a true distance at s_query when exact
    double s_query = 0;
    double speed = 0;
    bool exact = false;
    double floor = 0;      // distance the pair may shrink to in one step
    double reference = 0;  // distance when last re-based: a touching pair may not go below it
    int hint_a = -1, hint_b = -1;  // closest triangles at the last query
  };
  double LowerAt(const Pair& p, double s) const { return p.lower - p.speed * (s - p.s_query); }
  void Query(Pair* p, double s);

  const Scene& scene_;
  SceneState* state_;
  std::vector<Pair> pairs_;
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
