// Collision geometry of a world: one bounding-volume hierarchy per mesh (built once and shared),
// every body of the world (obstacles, graspable bodies, robot palms and links, mount pieces) and
// the rules that say which pairs may collide (reference §5.1). FCL stays behind this header.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "graspsim/math/rigid_transform.h"
#include "graspsim/multibody/world.h"

namespace graspsim::collision {

/// Which piece of a world a collision body is.
struct BodyRef {
  enum class Kind { kWorldBody, kRobotPalm, kRobotLink, kMount };
  Kind kind = Kind::kWorldBody;
  int index = 0;  ///< world body, robot, or connection (for a mount) index
  int chain = -1;
  int link = -1;
};

/// A mesh with its BVH, immutable once built; safe to share between threads.
class CollisionGeometry;

class CollisionModel {
 public:
  /// Builds BVHs for every mesh of the world (a mesh used by several bodies is built once) and
  /// the collision filter: within one robot, links of one chain never collide with each other,
  /// link 0 of each chain never with the palm, nor pairs the robot file disables or links whose
  /// collisionRule is Off (never with anything); a mounted robot's base and mount piece never
  /// with the parent chain's last link, nor with each other; static obstacles never with each
  /// other (they cannot move); GraspIt!'s Robonaut class also drops palm vs chain 0 link 1.
  /// Throws InputError if a body names a material the world's table does not have.
  explicit CollisionModel(const multibody::WorldModel& world);
  ~CollisionModel();
  CollisionModel(CollisionModel&&) noexcept;
  CollisionModel& operator=(CollisionModel&&) noexcept;

  int body_count() const { return static_cast<int>(refs_.size()); }
  const BodyRef& ref(int body) const { return refs_.at(body); }
  const std::string& name(int body) const { return names_.at(body); }
  const CollisionGeometry& geometry(int body) const { return *geometries_.at(body); }
  /// The body's material, an index into the world's MaterialTable.
  multibody::MaterialIndex material(int body) const { return materials_.at(body); }
  /// The collision body of a world body, robot palm or link (−1 if none).
  int FindBody(const BodyRef& ref) const;

  /// Whether the filter lets bodies a and b collide.
  bool MayCollide(int a, int b) const { return allowed_[a * refs_.size() + b]; }
  /// Every pair (a < b) that may collide, in a fixed order.
  const std::vector<std::pair<int, int>>& candidate_pairs() const { return pairs_; }

  /// Pose of every collision body (indexed like the bodies) from the world's poses.
  std::vector<math::RigidTransform> CalcBodyPoses(const multibody::WorldPoses& poses) const;

 private:
  std::vector<BodyRef> refs_;
  std::vector<std::string> names_;
  std::vector<std::shared_ptr<const CollisionGeometry>> geometries_;
  std::vector<multibody::MaterialIndex> materials_;
  std::vector<bool> allowed_;
  std::vector<std::pair<int, int>> pairs_;
};

/// True if the two meshes, placed at X_WA and X_WB, interpenetrate or touch.
bool CalcCollision(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                   const CollisionGeometry& b, const math::RigidTransform& X_WB);

struct DistanceResult {
  double distance = 0;                         ///< m; 0 when the meshes collide
  math::Vector3 p_WA = math::Vector3::Zero();  ///< nearest point on A, world frame
  math::Vector3 p_WB = math::Vector3::Zero();  ///< nearest point on B, world frame
  int triangle_a = -1, triangle_b = -1;
  bool colliding = false;
};
/// Minimum distance between two placed meshes (0 and `colliding` when they interpenetrate).
DistanceResult CalcDistance(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                            const CollisionGeometry& b, const math::RigidTransform& X_WB);

/// Bounds on the distance between two placed meshes: the true distance d lies in [lower, upper],
/// upper ≤ (1 + relative_error)·lower; `upper` is the distance of an actual triangle pair.
/// Interpenetrating (or touching) meshes give {0, 0, colliding}.
struct DistanceBound {
  double lower = 0;  ///< m
  double upper = 0;  ///< m
  bool colliding = false;
  int triangle_a = -1, triangle_b = -1;  ///< the pair at distance `upper`
};
/// A relative error of 0 gives the exact distance; a larger one prunes more of the hierarchies.
/// A hint (a triangle pair that was closest a moment ago) starts the search near the answer.
DistanceBound CalcDistanceBound(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                                const CollisionGeometry& b, const math::RigidTransform& X_WB,
                                double relative_error, int hint_a = -1, int hint_b = -1);
/// Whether some triangle pair of the two placed meshes is within `distance` (m); stops at the
/// first one found, so it is far cheaper than a distance query when the answer is yes.
bool AreWithin(const CollisionGeometry& a, const math::RigidTransform& X_WA,
               const CollisionGeometry& b, const math::RigidTransform& X_WB, double distance);
/// A lower bound from the two root bounding volumes alone (a few dozen flops).
double CalcRootDistanceBound(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                             const CollisionGeometry& b, const math::RigidTransform& X_WB);

/// How fast points of a moving body can go, per unit of a path parameter, in the body frame: a
/// linear velocity plus, per rotation, rate × (distance from its axis, or from a point, + slack).
/// Knowing directions lets a bound along a separating direction n be far tighter than the speed:
/// a finger sliding past an object at 8 mm does not close on it.
struct PointSpeedBound {
  struct Rotation {
    double rate = 0;                                ///< rad per unit of the path parameter
    math::Vector3 point_B = math::Vector3::Zero();  ///< on the axis (or the point)
    math::Vector3 axis_B = math::Vector3::UnitZ();  ///< unit, fixed in the body; if about_axis
    bool about_axis = true;  ///< distance from the axis; otherwise from the point (no direction)
    double slack = 0;        ///< m added to that distance
  };
  double linear = 0;  ///< speed of the translation part
  /// Unit direction of the translation, or zero when unknown: in the world frame when
  /// linear_fixed_in_world (a straight path; its component along a world direction does not
  /// change as the body turns), else fixed in the body frame (a prismatic joint's axis).
  math::Vector3 linear_direction = math::Vector3::Zero();
  bool linear_fixed_in_world = false;
  /// Bound on how fast the body frame turns (rad per unit of the path parameter): how fast a
  /// world direction turns in the body frame, which erodes directional bounds over a step.
  double angular_speed = 0;
  std::vector<Rotation> rotations;

  bool moves() const;
  /// Bound on the speed of every point within `radius` of c_B.
  double SpeedOfBall(const math::Vector3& c_B, double radius) const;
  /// Bound on the speed along the world direction that is n_B (unit) in the body frame at the
  /// start, for every point within `radius` of c_B: at most rate0 + growth·s after s. R_WB is
  /// the body's orientation now (for a translation direction given in the world).
  void SpeedOfBallAlong(const math::Vector3& c_B, double radius, const math::Vector3& n_B,
                        const math::Matrix3& R_WB, double* rate0, double* growth) const;
};

/// How far along a path two moving meshes are certainly apart by more than `floor`: a step of
/// the path parameter during which no point pair can close the gap, found over both
/// hierarchies with each bounding volume's own speed bound (tighter near a rotation axis than
/// one bound for the whole body). `distance` is that of the closest triangle pair met (an
/// upper bound on the true distance); interpenetrating meshes give step 0, colliding.
struct AdvanceBound {
  double step = 0;
  double distance = 0;
  int triangle_a = -1, triangle_b = -1;
  bool colliding = false;
};
AdvanceBound CalcAdvanceBound(const CollisionGeometry& a, const math::RigidTransform& X_WA,
                              const PointSpeedBound& speed_a, const CollisionGeometry& b,
                              const math::RigidTransform& X_WB, const PointSpeedBound& speed_b,
                              double floor, double relative_error, int hint_a = -1,
                              int hint_b = -1);

/// A pair of triangles (indices into each mesh) closer than a threshold, with their distance.
struct TrianglePair {
  int triangle_a = 0, triangle_b = 0;
  double distance = 0;
  math::Vector3 p_WA = math::Vector3::Zero(), p_WB = math::Vector3::Zero();
};
/// Every triangle pair of the two placed meshes within `threshold` (m) of each other, found by a
/// BVH traversal that prunes bounding-volume pairs farther apart (stack-notes §3, variant B).
std::vector<TrianglePair> CalcProximityPairs(const CollisionGeometry& a,
                                             const math::RigidTransform& X_WA,
                                             const CollisionGeometry& b,
                                             const math::RigidTransform& X_WB, double threshold);

/// Pairs of bodies (allowed by the filter) that interpenetrate at `X_WBody`.
std::vector<std::pair<int, int>> FindCollisions(const CollisionModel& model,
                                                const std::vector<math::RigidTransform>& X_WBody);

}  // namespace graspsim::collision
