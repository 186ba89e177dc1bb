// Small worlds built in code for collision and motion tests: boxes, plates and spheres in metres.
#pragma once

#include <memory>
#include <string>

#include "graspsim/geometry/primitive_meshes.h"
#include "graspsim/multibody/world.h"

namespace graspsim::testing {

inline multibody::WorldBody MakeBody(const std::string& name, geometry::TriangleMesh mesh,
                                     multibody::BodyRole role,
                                     const std::string& material = "wood") {
  auto body = std::make_shared<multibody::BodyModel>();
  body->name = name;
  body->material = material;
  body->mesh = std::make_shared<const geometry::TriangleMesh>(std::move(mesh));
  return {body, role, ""};
}

inline math::RigidTransform At(double x, double y, double z) {
  math::RigidTransform X = math::RigidTransform::Identity();
  X.translation() = math::Vector3(x, y, z);
  return X;
}

/// Adds a body at a pose to a world under construction.
inline void Add(multibody::World* world, multibody::WorldBody body,
                const math::RigidTransform& X_WB) {
  world->model.bodies.push_back(std::move(body));
  world->state.X_WBody.push_back(X_WB);
}

}  // namespace graspsim::testing
