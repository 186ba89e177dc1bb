#include "graspsim/grasp/epsilon_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include <Eigen/QR>

namespace graspsim::grasp {
namespace {

// The threshold of CalcGraspQuality: an origin this close to the boundary is on it.
constexpr double kBoundaryTolerance = 1e-10;
// Relative to the extent of the space. The bounds meet this closely; a point this close to a
// facet's plane is on it (the edges of one friction pyramid are coplanar, symmetric grasps have
// facets through many points), so it never splits the facet into slivers.
constexpr double kRelativeTolerance = 1e-12;
// A point set thinner than this (relative) in some direction is flat, as CalcAffineDimension
// judges it from variances of 1e-20.
constexpr double kRelativeFlatness = 1e-10;
// A facet plane derived from its neighbours' planes is kept when it passes this close
// (relative to the extent) to all its vertices; an eliminated plane typically does to 1e-16.
constexpr double kDerivedResidual = 1e-14;
// Ridge keys pack five vertex ids of 12 bits.
constexpr int kMaxVertices = 4095;

/// The support function of the L1 or L∞ space, and a point where it is attained.
class Support {
 public:
  Support(const std::vector<ContactWrenches>& wrenches, WrenchSpaceNorm norm)
      : wrenches_(wrenches), norm_(norm) {}

  /// The extent of the space: the largest wrench norm (L1), their sum over contacts (L∞).
  double Scale() const {
    double scale = 0;
    for (const auto& contact : wrenches_) {
      double largest = 0;
      for (const Wrench& w : contact) largest = std::max(largest, w.norm());
      scale = norm_ == WrenchSpaceNorm::kL1 ? std::max(scale, largest) : scale + largest;
    }
    return scale;
  }

  Wrench PointAlong(const Wrench& u) const {
    Wrench point = Wrench::Zero();
    double best_l1 = -std::numeric_limits<double>::infinity();
    for (const auto& contact : wrenches_) {
      // L∞: each contact adds its best edge when that helps, nothing otherwise.
      double best = norm_ == WrenchSpaceNorm::kL1 ? best_l1 : 0.0;
      const Wrench* chosen = nullptr;
      for (const Wrench& w : contact)
        if (const double value = u.dot(w); value > best) {
          best = value;
          chosen = &w;
        }
      if (chosen == nullptr) continue;
      if (norm_ == WrenchSpaceNorm::kL1) {
        best_l1 = best;
        point = *chosen;
      } else {
        point += *chosen;
      }
    }
    return point;
  }

 private:
  const std::vector<ContactWrenches>& wrenches_;
  WrenchSpaceNorm norm_;
};

using Vertices = std::array<int, 6>;  // ascending

struct Facet {
  Vertices vertices;
  /// neighbours[j]: the facet across the ridge without vertices[j].
  std::array<int, 6> neighbours;
  Wrench normal;  // unit, pointing away from the interior point
  double offset;  // normal·w = offset on the facet: the origin's signed distance
  bool alive = true;
  bool exact = true;  // the plane by elimination, not derived from its neighbours'
  int visited = -1;   // the iteration that last tested it for visibility
};

class InnerPolytope {
 public:
  InnerPolytope(const Support& support, double scale)
      : support_(support),
        tolerance_(kRelativeTolerance * scale),
        residual_(kDerivedResidual * scale) {
    facets_.reserve(4096);
    std::vector<std::pair<double, int>> heap;
    heap.reserve(4096);
    queue_ = decltype(queue_)(std::greater<>(), std::move(heap));
  }

  /// Seven affinely independent support points, each the farthest found off the span of those
  /// before; fewer (and the dimension they span) when the space is flat.
  int FindSimplex(double flatness) {
    vertices_.push_back(support_.PointAlong(Wrench::Unit(0)));
    while (vertices_.size() < 7) {
      const int k = static_cast<int>(vertices_.size()) - 1;
      Eigen::Matrix<double, 6, 6> directions = Eigen::Matrix<double, 6, 6>::Identity();
      if (k > 0) {
        Eigen::Matrix<double, 6, Eigen::Dynamic> edges(6, k);
        for (int j = 0; j < k; ++j) edges.col(j) = vertices_[j + 1] - vertices_[0];
        directions =
            Eigen::HouseholderQR<Eigen::Matrix<double, 6, Eigen::Dynamic>>(edges).householderQ();
      }
      double farthest = flatness;
      Wrench chosen = Wrench::Zero();
      for (int j = k; j < 6; ++j)
        for (double sign : {1.0, -1.0}) {
          const Wrench p = support_.PointAlong(sign * directions.col(j));
          if (const double d = std::abs((p - vertices_[0]).dot(directions.col(j))); d > farthest) {
            farthest = d;
            chosen = p;
          }
        }
      if (farthest == flatness) return k;
      vertices_.push_back(chosen);
    }
    interior_ = Wrench::Zero();
    for (const Wrench& v : vertices_) interior_ += v;
    interior_ /= 7;
    for (int omit = 0; omit < 7; ++omit) {
      Vertices facet;
      for (int j = 0, n = 0; j < 7; ++j)
        if (j != omit) facet[n++] = j;
      if (!AddFacet(facet)) return -1;
    }
    // Facet i omits vertex i; across its ridge without vertices[j] lies the facet omitting that.
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 6; ++j) facets_[i].neighbours[j] = facets_[i].vertices[j];
    return 6;
  }

  /// The alive facet nearest the origin (most negative offset when the origin is outside).
  int Nearest() {
    while (true) {
      while (!queue_.empty() && !facets_[queue_.top().second].alive) queue_.pop();
      if (queue_.empty()) return -1;
      const int top = queue_.top().second;
      Facet& f = facets_[top];
      if (f.exact) return top;
      // Its plane came from its neighbours' (AddCone): recompute it by elimination before it
      // decides anything, and requeue it when it is no longer the nearest.
      queue_.pop();
      Wrench normal;
      double offset;
      if (!CalcPlane(f.vertices, &normal, &offset)) return -2;
      f.normal = normal;
      f.offset = offset;
      f.exact = true;
      queue_.emplace(offset, top);
    }
  }

  const Facet& facet(int i) const { return facets_[i]; }
  /// An upper bound h(u) for ε found by a support query. The queue's front never lies beyond the
  /// smallest one: some facet is at most ε away (the one the ray to the nearest boundary point of
  /// the space leaves P through, or one the origin is beyond), and every h(u) ≥ ε. So facets
  /// farther (by more than the tolerance, for derived planes) are never queued; they stay in P
  /// for the visibility walks and adjacency.
  void Bound(double upper) { bound_ = std::min(bound_, upper + tolerance_); }
  double tolerance() const { return tolerance_; }
  int vertex_count() const { return static_cast<int>(vertices_.size()); }
  int facet_count() const { return alive_; }

  bool IsVertex(const Wrench& p) const {
    return std::find(vertices_.begin(), vertices_.end(), p) != vertices_.end();
  }

  /// Beneath–beyond: replaces the facets p sees (connected to `seen`, which it does) by cones
  /// from p over their horizon. False when the result would not be a closed polytope.
  bool Add(const Wrench& p, int seen, int iteration) {
    if (vertex_count() >= kMaxVertices) return false;
    const int apex = vertex_count();
    vertices_.push_back(p);
    std::vector<int>& visible = visible_;
    visible.assign(1, seen);
    facets_[seen].visited = iteration;
    facets_[seen].alive = false;
    std::vector<Horizon>& horizon = horizon_;
    horizon.clear();
    for (std::size_t i = 0; i < visible.size(); ++i) {
      const Facet& f = facets_[visible[i]];
      for (int j = 0; j < 6; ++j) {
        const int g = f.neighbours[j];
        Facet& neighbour = facets_[g];
        if (neighbour.visited == iteration) {
          if (!neighbour.alive) continue;  // visible: already queued
          horizon.push_back({visible[i], g, j});
          continue;
        }
        if (neighbour.normal.dot(p) - neighbour.offset > tolerance_) {
          neighbour.visited = iteration;
          neighbour.alive = false;
          visible.push_back(g);
        } else {
          // Not visible; it may border several visible facets, so it is not marked.
          horizon.push_back({visible[i], g, j});
        }
      }
    }
    alive_ -= static_cast<int>(visible.size());
    // A facet found not visible from one side and later visible from another (only through
    // rounding) would leave a dangling ridge.
    for (const Horizon& h : horizon)
      if (!facets_[h.outside].alive) return false;

    // Every new ridge (through the apex) must be shared by exactly two new facets: a closed
    // polytope. Paired by an open-addressing hash table of their keys.
    std::size_t size = 16;
    int shift = 60;  // 64 − log2(size): the hash keeps the top bits
    for (; size < 10 * horizon.size(); size *= 2) --shift;
    // Entries of earlier iterations count as empty: no clearing.
    if (table_.size() < size) table_.resize(size, Ridge{0, -1, 0, -1});
    int unpaired = 0;
    for (const Horizon& h : horizon) {
      const int created = static_cast<int>(facets_.size());
      const Vertices& old = facets_[h.inside].vertices;
      Vertices cone;
      for (int j = 0; j < h.ridge; ++j) cone[j] = old[j];
      for (int j = h.ridge + 1; j < 6; ++j) cone[j - 1] = old[j];
      cone[5] = apex;  // the largest id: the vertices stay ascending
      if (!AddCone(cone, h.inside, h.outside)) return false;
      Facet& facet = facets_[created];
      facet.visited = iteration;
      facet.neighbours[5] = h.outside;
      Facet& outside = facets_[h.outside];
      int back = 0;
      while (back < 6 && outside.neighbours[back] != h.inside) ++back;
      if (back == 6) return false;
      outside.neighbours[back] = created;
      // The other five ridges contain the apex and are shared with other new facets. Their keys
      // pack the vertices before the omitted one and those after it.
      std::uint64_t prefix[5], suffix[7];
      prefix[0] = 0;
      for (int j = 0; j < 4; ++j)
        prefix[j + 1] = prefix[j] << 12 | static_cast<std::uint64_t>(cone[j]);
      suffix[6] = 0;
      for (int j = 5; j >= 1; --j)
        suffix[j] = static_cast<std::uint64_t>(cone[j]) << (12 * (5 - j)) | suffix[j + 1];
      for (int j = 0; j < 5; ++j) {
        const std::uint64_t key = prefix[j] << (12 * (5 - j)) | suffix[j + 1];
        std::size_t i = (key * 0x9E3779B97F4A7C15ull) >> shift;
        while (true) {
          Ridge& r = table_[i];
          if (r.iteration != iteration) {
            r = {key, created, j, iteration};
            ++unpaired;
            break;
          }
          if (r.key == key) {
            if (r.slot < 0) return false;  // a third facet on this ridge
            facets_[r.facet].neighbours[r.slot] = created;
            facets_[created].neighbours[j] = r.facet;
            r.slot = -1;
            --unpaired;
            break;
          }
          i = (i + 1) & (size - 1);
        }
      }
    }
    if (unpaired != 0) return false;
    return true;
  }

 private:
  /// The unit vector orthogonal to the five edges from the first vertex: Gaussian elimination
  /// with full pivoting on the 5 × 6 edge matrix, then back substitution with the free column
  /// set to 1. A fixed-size hand-written elimination: Eigen's QR of a 6 × 5 block was most of
  /// the search's time. False when the edges are (nearly) dependent.
  bool CalcNullVector(const Vertices& vertices, Wrench* normal) const {
    double e[5][6];
    for (int r = 0; r < 5; ++r)
      for (int c = 0; c < 6; ++c)
        e[r][c] = vertices_[vertices[r + 1]][c] - vertices_[vertices[0]][c];
    int column[6] = {0, 1, 2, 3, 4, 5};
    double largest_pivot = 0;
    for (int k = 0; k < 5; ++k) {
      int pr = k, pc = k;
      for (int r = k; r < 5; ++r)
        for (int c = k; c < 6; ++c)
          if (std::abs(e[r][c]) > std::abs(e[pr][pc])) {
            pr = r;
            pc = c;
          }
      const double pivot = std::abs(e[pr][pc]);
      if (k == 0) largest_pivot = pivot;
      if (!(pivot > 1e-14 * largest_pivot) || pivot == 0) return false;
      if (pr != k)
        for (int c = 0; c < 6; ++c) std::swap(e[k][c], e[pr][c]);
      if (pc != k) {
        for (int r = 0; r < 5; ++r) std::swap(e[r][k], e[r][pc]);
        std::swap(column[k], column[pc]);
      }
      for (int r = k + 1; r < 5; ++r) {
        const double factor = e[r][k] / e[k][k];
        for (int c = k; c < 6; ++c) e[r][c] -= factor * e[k][c];
      }
    }
    double x[6];
    x[5] = 1;
    for (int k = 4; k >= 0; --k) {
      double sum = e[k][5];
      for (int c = k + 1; c < 5; ++c) sum += e[k][c] * x[c];
      x[k] = -sum / e[k][k];
    }
    for (int c = 0; c < 6; ++c) (*normal)[column[c]] = x[c];
    normal->normalize();
    return true;
  }

  /// The plane through a simplex, oriented away from the interior point; false when the simplex
  /// is degenerate.
  bool CalcPlane(const Vertices& vertices, Wrench* normal, double* offset) const {
    if (!CalcNullVector(vertices, normal)) return false;
    return Orient(vertices, normal, offset);
  }

  bool Orient(const Vertices& vertices, Wrench* normal, double* offset) const {
    double sum = 0;
    for (int v : vertices) sum += normal->dot(vertices_[v]);
    sum /= 6;
    const double depth = sum - normal->dot(interior_);
    if (std::abs(depth) <= tolerance_) return false;
    if (depth < 0) {
      *normal = -*normal;
      sum = -sum;
    }
    *offset = sum;
    return true;
  }

  void Push(const Vertices& vertices, const Wrench& normal, double offset, bool exact) {
    if (offset <= bound_) queue_.emplace(offset, static_cast<int>(facets_.size()));
    Facet& facet = facets_.emplace_back();
    facet.vertices = vertices;
    facet.neighbours.fill(-1);
    facet.normal = normal;
    facet.offset = offset;
    facet.exact = exact;
    ++alive_;
  }

  /// A simplex facet with its plane; false when the simplex is degenerate.
  bool AddFacet(const Vertices& vertices) {
    Wrench normal;
    double offset;
    if (!CalcPlane(vertices, &normal, &offset)) return false;
    Push(vertices, normal, offset, true);
    return true;
  }

  /// The cone from the apex (vertices[5]) over the ridge between facets inside (visible from the
  /// apex) and outside (not). The ridge's orthogonal complement is spanned by their normals, so
  /// the new normal is the combination of the two orthogonal to apex − ridge vertex: a few dot
  /// products instead of an elimination. Accepted only when the plane passes through all six
  /// vertices to kDerivedResidual of the extent; else by elimination.
  bool AddCone(const Vertices& vertices, int inside, int outside) {
    const Wrench& a = facets_[inside].normal;
    const Wrench& b = facets_[outside].normal;
    const Wrench d = vertices_[vertices[5]] - vertices_[vertices[0]];
    Wrench normal = a.dot(d) * b - b.dot(d) * a;
    const double length = normal.norm();
    if (length > 0) {
      normal /= length;
      double low = std::numeric_limits<double>::infinity(), high = -low, sum = 0;
      for (int v : vertices) {
        const double value = normal.dot(vertices_[v]);
        low = std::min(low, value);
        high = std::max(high, value);
        sum += value;
      }
      double offset = sum / 6;
      const double depth = offset - normal.dot(interior_);
      if (high - low <= residual_ && std::abs(depth) > tolerance_) {
        if (depth < 0) {
          normal = -normal;
          offset = -offset;
        }
        Push(vertices, normal, offset, false);
        return true;
      }
    }
    return AddFacet(vertices);
  }

  struct Ridge {
    std::uint64_t key;
    int facet, slot;  // slot −1: paired
    int iteration;    // the Add that stored it
  };
  struct Horizon {
    int inside, outside, ridge;
  };
  std::vector<int> visible_;      // reused by Add
  std::vector<Horizon> horizon_;  // reused by Add

  const Support& support_;
  double tolerance_;
  double residual_;
  double bound_ = std::numeric_limits<double>::infinity();
  std::vector<Ridge> table_;  // reused by Add
  std::vector<Wrench> vertices_;
  Wrench interior_ = Wrench::Zero();
  std::vector<Facet> facets_;
  int alive_ = 0;
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>>
      queue_;
};

}  // namespace

EpsilonSearch SearchEpsilon(const std::vector<ContactWrenches>& wrenches,
                            const EpsilonSearchOptions& options) {
  EpsilonSearch result;
  const Support support(wrenches, options.norm);
  const double scale = support.Scale();
  if (!(scale > 0)) {
    result.completed = true;
    result.problem = wrenches.empty() ? "no contacts" : "the contact wrenches are all zero";
    return result;
  }
  InnerPolytope polytope(support, scale);
  const int dimension = polytope.FindSimplex(kRelativeFlatness * scale);
  if (dimension < 0) {
    result.problem = "the initial simplex is degenerate";
    return result;
  }
  if (dimension < 6) {
    result.completed = true;
    result.problem = "the contact wrenches span only " + std::to_string(dimension) +
                     " of the 6 wrench dimensions";
    result.vertices = polytope.vertex_count();
    return result;
  }
  const auto finish = [&](const Facet& nearest, double upper, bool closure) {
    result.completed = true;
    result.lower_bound = nearest.offset;
    result.upper_bound = upper;
    result.worst_wrench = nearest.normal;
    result.force_closure = closure;
    result.epsilon = closure ? nearest.offset : -1;
    result.vertices = polytope.vertex_count();
    result.facets = polytope.facet_count();
    return result;
  };
  // While the origin is outside the polytope the nearest facet is the one it is farthest beyond:
  // growing there either swallows the origin or finds a direction no wrench can oppose.
  while (true) {
    const int nearest = polytope.Nearest();
    if (nearest == -2) {
      result.problem = "the inner polytope lost consistency through rounding";
      return result;
    }
    if (nearest < 0) {
      result.problem = "the inner polytope lost its facets";
      return result;
    }
    const Facet& facet = polytope.facet(nearest);
    const Wrench p = support.PointAlong(facet.normal);
    const double upper = facet.normal.dot(p);
    polytope.Bound(upper);
    if (upper <= kBoundaryTolerance) {
      // No wrench has a positive component along this normal: the origin is not inside.
      return finish(facet, upper, false);
    }
    if (upper - facet.offset <= polytope.tolerance())
      return finish(facet, upper, facet.offset > kBoundaryTolerance);
    if (polytope.IsVertex(p)) {
      result.problem = "a vertex of the inner polytope is beyond its nearest facet";
      return result;
    }
    if (result.iterations >= options.max_iterations) {
      result.problem = "the iteration cap of " + std::to_string(options.max_iterations) +
                       " support points was reached";
      return result;
    }
    ++result.iterations;
    if (!polytope.Add(p, nearest, result.iterations)) {
      result.problem = "the inner polytope lost consistency through rounding";
      return result;
    }
  }
}

}  // namespace graspsim::grasp
