#include "graspsim/collision/collision_model.h"

#include <map>

#include "collision/internal_collision_geometry.h"

namespace graspsim::collision {

CollisionGeometry::CollisionGeometry(std::shared_ptr<const geometry::TriangleMesh> mesh)
    : mesh_(std::move(mesh)), bvh_(std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>()) {
  std::vector<fcl::Vector3d> vertices(mesh_->vertices.begin(), mesh_->vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh_->triangles.size());
  for (const auto& t : mesh_->triangles) triangles.emplace_back(t[0], t[1], t[2]);
  bvh_->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  bvh_->addSubModel(vertices, triangles);
  bvh_->endModel();

  vertex_triangle_offsets_.assign(mesh_->vertices.size() + 1, 0);
  for (const auto& t : mesh_->triangles)
    for (const int v : t) ++vertex_triangle_offsets_[v + 1];
  for (size_t v = 0; v < mesh_->vertices.size(); ++v)
    vertex_triangle_offsets_[v + 1] += vertex_triangle_offsets_[v];
  vertex_triangles_.resize(vertex_triangle_offsets_.back());
  std::vector<int> filled(vertex_triangle_offsets_.begin(), vertex_triangle_offsets_.end() - 1);
  for (size_t t = 0; t < mesh_->triangles.size(); ++t)
    for (const int v : mesh_->triangles[t]) vertex_triangles_[filled[v]++] = static_cast<int>(t);
}

CollisionModel::~CollisionModel() = default;
CollisionModel::CollisionModel(CollisionModel&&) noexcept = default;
CollisionModel& CollisionModel::operator=(CollisionModel&&) noexcept = default;

CollisionModel::CollisionModel(const multibody::WorldModel& world) {
  std::map<const geometry::TriangleMesh*, std::shared_ptr<const CollisionGeometry>> built;
  auto add = [&](const BodyRef& ref, const multibody::BodyModel& body) {
    auto& geometry = built[body.mesh.get()];
    if (!geometry) geometry = std::make_shared<const CollisionGeometry>(body.mesh);
    refs_.push_back(ref);
    names_.push_back(body.name);
    geometries_.push_back(geometry);
    materials_.push_back(world.materials.FindOrThrow(body.material));
  };
  using Kind = BodyRef::Kind;
  for (size_t b = 0; b < world.bodies.size(); ++b)
    add({Kind::kWorldBody, static_cast<int>(b), -1, -1}, *world.bodies[b].model);
  for (size_t r = 0; r < world.robots.size(); ++r) {
    const auto& robot = *world.robots[r].model;
    add({Kind::kRobotPalm, static_cast<int>(r), -1, 0}, robot.palm);
    for (size_t c = 0; c < robot.chains.size(); ++c)
      for (size_t l = 0; l < robot.chains[c].links.size(); ++l)
        add({Kind::kRobotLink, static_cast<int>(r), static_cast<int>(c), static_cast<int>(l)},
            robot.chains[c].links[l].body);
  }
  for (size_t c = 0; c < world.connections.size(); ++c)
    if (world.connections[c].mount)
      add({Kind::kMount, static_cast<int>(c), -1, -1}, *world.connections[c].mount);

  const size_t n = refs_.size();
  allowed_.assign(n * n, true);
  auto forbid = [&](int a, int b) {
    if (a < 0 || b < 0) return;
    allowed_[a * n + b] = allowed_[b * n + a] = false;
  };
  for (size_t a = 0; a < n; ++a) {
    forbid(static_cast<int>(a), static_cast<int>(a));
    for (size_t b = a + 1; b < n; ++b) {
      const BodyRef &x = refs_[a], &y = refs_[b];
      const bool same_robot = x.kind != Kind::kWorldBody && x.kind != Kind::kMount &&
                              y.kind != Kind::kWorldBody && y.kind != Kind::kMount &&
                              x.index == y.index;
      if (x.kind == Kind::kWorldBody && y.kind == Kind::kWorldBody &&
          world.bodies[x.index].role == multibody::BodyRole::kObstacle &&
          world.bodies[y.index].role == multibody::BodyRole::kObstacle)
        forbid(static_cast<int>(a), static_cast<int>(b));
      if (!same_robot) continue;
      const bool x_link = x.kind == Kind::kRobotLink, y_link = y.kind == Kind::kRobotLink;
      if (x_link && y_link && x.chain == y.chain) forbid(static_cast<int>(a), static_cast<int>(b));
      if ((x.kind == Kind::kRobotPalm && y_link && y.link == 0) ||
          (y.kind == Kind::kRobotPalm && x_link && x.link == 0))
        forbid(static_cast<int>(a), static_cast<int>(b));
    }
  }
  for (size_t r = 0; r < world.robots.size(); ++r) {
    const auto& robot = *world.robots[r].model;
    const int robot_index = static_cast<int>(r);
    auto body_of = [&](const multibody::LinkRef& link) {
      return link.chain < 0 ? FindBody({Kind::kRobotPalm, robot_index, -1, 0})
                            : FindBody({Kind::kRobotLink, robot_index, link.chain, link.link});
    };
    for (const auto& pair : robot.disabled_collisions)
      forbid(body_of(pair.first), body_of(pair.second));
    if (robot.class_name == "Robonaut") forbid(body_of({-1, 0}), body_of({0, 1}));
    for (size_t c = 0; c < robot.chains.size(); ++c)
      for (size_t l = 0; l < robot.chains[c].links.size(); ++l)
        if (robot.chains[c].links[l].collisions_off) {
          const int body = body_of({static_cast<int>(c), static_cast<int>(l)});
          for (size_t other = 0; other < n; ++other) forbid(body, static_cast<int>(other));
        }
  }
  for (size_t c = 0; c < world.connections.size(); ++c) {
    const auto& connection = world.connections[c];
    const auto& parent = *world.robots[connection.parent_robot].model;
    const int parent_last =
        FindBody({Kind::kRobotLink, connection.parent_robot, connection.parent_chain,
                  static_cast<int>(parent.chains[connection.parent_chain].links.size()) - 1});
    const int child_base = FindBody({Kind::kRobotPalm, connection.child_robot, -1, 0});
    const int mount = FindBody({Kind::kMount, static_cast<int>(c), -1, -1});
    forbid(parent_last, child_base);
    forbid(parent_last, mount);
    forbid(mount, child_base);
  }
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b)
      if (allowed_[a * n + b]) pairs_.emplace_back(static_cast<int>(a), static_cast<int>(b));
}

int CollisionModel::FindBody(const BodyRef& ref) const {
  for (size_t i = 0; i < refs_.size(); ++i) {
    const BodyRef& r = refs_[i];
    if (r.kind != ref.kind || r.index != ref.index) continue;
    if (r.kind == BodyRef::Kind::kRobotLink && (r.chain != ref.chain || r.link != ref.link))
      continue;
    return static_cast<int>(i);
  }
  return -1;
}

std::vector<math::RigidTransform> CollisionModel::CalcBodyPoses(
    const multibody::WorldPoses& poses) const {
  std::vector<math::RigidTransform> X_WBody;
  X_WBody.reserve(refs_.size());
  for (const BodyRef& ref : refs_) {
    switch (ref.kind) {
      case BodyRef::Kind::kWorldBody:
        X_WBody.push_back(poses.X_WBody.at(ref.index));
        break;
      case BodyRef::Kind::kRobotPalm:
        X_WBody.push_back(poses.robots.at(ref.index).X_WPalm);
        break;
      case BodyRef::Kind::kRobotLink:
        X_WBody.push_back(poses.robots.at(ref.index).X_WLink.at(ref.chain).at(ref.link));
        break;
      case BodyRef::Kind::kMount:
        X_WBody.push_back(poses.X_WMount.at(ref.index));
        break;
    }
  }
  return X_WBody;
}

}  // namespace graspsim::collision
