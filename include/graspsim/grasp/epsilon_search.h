// Force closure and ε without the full hull (docs/adr/0005-fast-epsilon.md): an expanding inner
// polytope driven by the support function of the wrench space. ε is the minimum over unit u of
// h(u) = max over the space of u·w; every facet of a polytope spanned by points of the space
// bounds ε from below (its distance from the origin, once the origin is inside), and the support
// value along that facet's normal bounds it from above. The search grows the polytope towards
// its nearest facet until the two bounds meet.
#pragma once

#include <string>
#include <vector>

#include "graspsim/grasp/wrench_space.h"

namespace graspsim::grasp {

struct EpsilonSearchOptions {
  WrenchSpaceNorm norm = WrenchSpaceNorm::kL1;
  /// Support points added at most; reaching it leaves the search incomplete (the caller then
  /// builds the hull instead). It has not been reached in any test.
  int max_iterations = 4000;
};

struct EpsilonSearch {
  /// False when the search gave up (the iteration cap, or its polytope lost consistency through
  /// rounding): then nothing else here is meaningful and `problem` says why.
  bool completed = false;
  /// The origin is strictly inside the space: ε > 1e-10, the threshold of CalcGraspQuality.
  bool force_closure = false;
  double epsilon = -1;  ///< lower_bound when force closure, else −1
  /// The certificate: lower_bound ≤ min over unit u of h(u) ≤ upper_bound, where lower_bound is
  /// the distance from the origin to the nearest facet of the inner polytope (signed: negative
  /// when the origin is outside it) and upper_bound = h(worst_wrench). Without force closure
  /// upper_bound ≤ 1e-10 + tolerance: worst_wrench is a direction the grasp cannot resist.
  double lower_bound = 0;
  double upper_bound = 0;
  /// The unit outward normal of the inner polytope's nearest facet at the end (zero for a flat
  /// space): as GraspQuality::worst_wrench.
  Wrench worst_wrench = Wrench::Zero();
  int vertices = 0;     ///< support points spanning the final inner polytope
  int facets = 0;       ///< its facets (simplices)
  int iterations = 0;   ///< support queries after the initial simplex
  std::string problem;  ///< why there is no force closure for a flat space, or why it gave up
};

/// Thread-safe: all state is local to the call.
EpsilonSearch SearchEpsilon(const std::vector<ContactWrenches>& wrenches,
                            const EpsilonSearchOptions& options = {});

}  // namespace graspsim::grasp
