// Contact reduction: merge duplicates, group by normal, keep each group's perimeter.
#include <algorithm>
#include <numeric>

#include "collision/internal_contact_reduction.h"

namespace graspsim::collision::internal {
namespace {

using math::Vector3;

bool SameContact(const RawContact& x, const RawContact& y) {
  return (x.p_ACa - y.p_ACa).norm() <= kDuplicatePositionTolerance &&
         (x.p_ACb - y.p_ACb).norm() <= kDuplicatePositionTolerance &&
         x.nhat_A_A.dot(y.nhat_A_A) > 1 - kDuplicateNormalTolerance;
}

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

std::vector<RawContact> RemoveDuplicateContacts(const std::vector<RawContact>& contacts) {
  std::vector<RawContact> unique;
  for (const auto& contact : contacts) {
    auto same = std::find_if(unique.begin(), unique.end(),
                             [&](const RawContact& kept) { return SameContact(kept, contact); });
    if (same == unique.end()) {
      unique.push_back(contact);
    } else if (contact.distance < same->distance) {
      *same = contact;
    }
  }
  return unique;
}

// A monotone-chain hull of our own: the groups are planar and hold a few dozen points, and qhull
// is not linked into this layer.
std::vector<int> CalcConvexHull2d(const std::vector<Eigen::Vector2d>& points,
                                  double line_tolerance) {
  // Coincident points count once; the first (by index) stands for them.
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    if (std::none_of(order.begin(), order.end(),
                     [&](int kept) { return (points[kept] - points[i]).norm() <= line_tolerance; }))
      order.push_back(i);
  if (order.size() <= 2) return order;
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    return points[i].x() < points[j].x() ||
           (points[i].x() == points[j].x() && points[i].y() < points[j].y());
  });
  // Pops the last hull point while it is not strictly left of the line from the one before it
  // to the new point (within the tolerance, which drops points on a hull edge).
  auto extend = [&](std::vector<int>* chain, int next) {
    while (chain->size() >= 2) {
      const auto& o = points[(*chain)[chain->size() - 2]];
      const auto& a = points[chain->back()];
      const auto& b = points[next];
      if (Cross(o, a, b) > line_tolerance * (b - o).norm()) break;
      chain->pop_back();
    }
    chain->push_back(next);
  };
  std::vector<int> lower, upper;
  for (const int i : order) extend(&lower, i);
  for (auto it = order.rbegin(); it != order.rend(); ++it) extend(&upper, *it);
  lower.pop_back();
  upper.pop_back();
  lower.insert(lower.end(), upper.begin(), upper.end());
  return lower;
}

std::vector<RawContact> ReduceToPerimeter(const std::vector<RawContact>& contacts) {
  // Nearest first, so that of two points the hull sees as one the nearer stands for both.
  std::vector<int> by_distance(contacts.size());
  std::iota(by_distance.begin(), by_distance.end(), 0);
  std::stable_sort(by_distance.begin(), by_distance.end(),
                   [&](int i, int j) { return contacts[i].distance < contacts[j].distance; });

  std::vector<std::vector<int>> groups;  // the first member's normal is the group's
  for (const int i : by_distance) {
    auto group = std::find_if(groups.begin(), groups.end(), [&](const std::vector<int>& g) {
      return contacts[g.front()].nhat_A_A.dot(contacts[i].nhat_A_A) > 1 - kGroupNormalTolerance;
    });
    if (group == groups.end()) {
      groups.push_back({i});
    } else {
      group->push_back(i);
    }
  }

  std::vector<RawContact> perimeter;
  for (const auto& group : groups) {
    const Vector3& n = contacts[group.front()].nhat_A_A;
    const Vector3 u = n.unitOrthogonal(), v = n.cross(u);
    std::vector<Eigen::Vector2d> points;
    points.reserve(group.size());
    for (const int i : group)
      points.emplace_back(contacts[i].p_ACa.dot(u), contacts[i].p_ACa.dot(v));
    for (const int k : CalcConvexHull2d(points, kHullLineTolerance))
      perimeter.push_back(contacts[group[k]]);
  }
  return perimeter;
}

}  // namespace graspsim::collision::internal
