#include "graspsim/motion/scene.h"

#include <algorithm>
#include <cmath>

namespace graspsim::motion {
namespace {

using collision::BodyRef;

double MaxNorm(const geometry::TriangleMesh& mesh, const math::RigidTransform& X) {
  double r = 0;
  for (const auto& p : mesh.vertices) r = std::max(r, (X * p).norm());
  return r;
}

double MaxAxisDistance(const geometry::TriangleMesh& mesh, const math::RigidTransform& X) {
  double r = 0;
  for (const auto& p : mesh.vertices) r = std::max(r, (X * p).head<2>().norm());
  return r;
}

// Largest |d| a joint's DH translation along z can take.
double MaxAbsD(const multibody::JointModel& joint) {
  if (joint.type == multibody::JointType::kRevolute) return std::abs(joint.d);
  return std::max(std::abs(joint.min_value + joint.offset),
                  std::abs(joint.max_value + joint.offset));
}

// Levers of one link about every joint up to its last, from the link mesh (in the link frame, the
// frame after its last joint). θ rotates about the joint axis, so it changes no distance to that
// axis; the other DH terms are applied. For earlier joints, the distance to their axis is bounded
// by the distance to their frame origin, which the chain of DH translations bounds.
std::vector<double> LinkLevers(const multibody::ChainModel& chain, int link) {
  const auto& mesh = *chain.links[link].body.mesh;
  const int last = chain.links[link].last_joint;
  std::vector<double> lever(last + 1, 0.0);
  const auto& joint = chain.joints[last];
  const math::RigidTransform X_no_theta =
      math::CalcDhTransform(0, 0, joint.a, joint.alpha);  // Tx(a)·Rx(α); Tz(d) added below
  double reach;  // max distance of the link's points from the origin of the last joint's frame
  if (joint.type == multibody::JointType::kRevolute) {
    math::RigidTransform X = math::RigidTransform::Identity();
    X.translation().z() = joint.d;
    X = X * X_no_theta;
    lever[last] = MaxAxisDistance(mesh, X);
    reach = MaxNorm(mesh, X);
  } else {
    reach = MaxNorm(mesh, X_no_theta) + MaxAbsD(joint);
    lever[last] = reach;  // unused for a prismatic joint
  }
  for (int j = last - 1; j >= 0; --j) {
    reach += std::hypot(chain.joints[j].a, MaxAbsD(chain.joints[j]));
    lever[j] = reach;
  }
  return lever;
}

}  // namespace

Scene::Scene(multibody::World world) : world_(std::move(world)), collision_(world_.model) {
  multibody::ValidateWorld(world_);
  const auto& model = world_.model;
  for (size_t b = 0; b < model.bodies.size(); ++b)
    world_body_.push_back(collision_.FindBody({BodyRef::Kind::kWorldBody, static_cast<int>(b)}));
  const int robots = static_cast<int>(model.robots.size());
  link_body_.resize(robots);
  lever_.resize(robots);
  for (int r = 0; r < robots; ++r) {
    const auto& robot = *model.robots[r].model;
    palm_body_.push_back(collision_.FindBody({BodyRef::Kind::kRobotPalm, r, -1, 0}));
    link_body_[r].resize(robot.chains.size());
    lever_[r].resize(robot.chains.size());
    for (size_t c = 0; c < robot.chains.size(); ++c)
      for (size_t l = 0; l < robot.chains[c].links.size(); ++l) {
        link_body_[r][c].push_back(collision_.FindBody(
            {BodyRef::Kind::kRobotLink, r, static_cast<int>(c), static_cast<int>(l)}));
        lever_[r][c].push_back(LinkLevers(robot.chains[c], static_cast<int>(l)));
      }
  }
  const int bodies = collision_.body_count();
  carries_.assign(robots, std::vector<bool>(bodies, false));
  // A robot carries its own bodies and, through its connections, its children's.
  auto own = [&](int r, int body) {
    if (body >= 0) carries_[r][body] = true;
  };
  for (int r = 0; r < robots; ++r) {
    std::vector<int> stack{r};
    for (int guard = 0; !stack.empty() && guard <= robots; ++guard) {
      const int s = stack.back();
      stack.pop_back();
      own(r, palm_body_[s]);
      for (const auto& chain : link_body_[s])
        for (int body : chain) own(r, body);
      for (size_t c = 0; c < model.connections.size(); ++c)
        if (model.connections[c].parent_robot == s) {
          own(r, collision_.FindBody({BodyRef::Kind::kMount, static_cast<int>(c), -1, -1}));
          stack.push_back(model.connections[c].child_robot);
        }
    }
  }
  carried_.resize(robots);
  for (int r = 0; r < robots; ++r)
    for (int b = 0; b < bodies; ++b)
      if (carries_[r][b]) carried_[r].push_back(b);

  mesh_radius_.resize(bodies);
  for (int b = 0; b < bodies; ++b) {
    const BodyRef& ref = collision_.ref(b);
    const multibody::BodyModel* body = nullptr;
    switch (ref.kind) {
      case BodyRef::Kind::kWorldBody:
        body = model.bodies[ref.index].model.get();
        break;
      case BodyRef::Kind::kRobotPalm:
        body = &model.robots[ref.index].model->palm;
        break;
      case BodyRef::Kind::kRobotLink:
        body = &model.robots[ref.index].model->chains[ref.chain].links[ref.link].body;
        break;
      case BodyRef::Kind::kMount:
        body = model.connections[ref.index].mount.get();
        break;
    }
    mesh_radius_[b] = MaxNorm(*body->mesh, math::RigidTransform::Identity());
  }
}

int Scene::world_body(int body) const { return world_body_.at(body); }

SceneState MakeSceneState(const Scene& scene, multibody::WorldState world) {
  SceneState state;
  state.world = std::move(world);
  UpdatePoses(scene, &state);
  FindAllContacts(scene, &state);
  return state;
}

void UpdatePoses(const Scene& scene, SceneState* state) {
  state->poses = multibody::CalcWorldPoses(scene.world(), state->world);
  state->X_WBody = scene.collision().CalcBodyPoses(state->poses);
}

void FindAllContacts(const Scene& scene, SceneState* state) {
  state->contacts.clear();
  const double threshold = scene.contact_threshold();
  const auto& model = scene.collision();
  const auto& X = state->X_WBody;
  for (const auto& [a, b] : model.candidate_pairs()) {
    if (collision::CalcRootDistanceBound(model.geometry(a), X[a], model.geometry(b), X[b]) >
        threshold)
      continue;
    const auto bound =
        collision::CalcDistanceBound(model.geometry(a), X[a], model.geometry(b), X[b], 0.0);
    if (bound.colliding || bound.upper > threshold) continue;
    for (auto& contact :
         collision::FindContacts(model, a, b, X, scene.world().materials, {threshold, 8})) {
      state->contacts.push_back(collision::MateOf(contact, X[b]));
      state->contacts.push_back(std::move(contact));
    }
  }
}

std::vector<std::pair<int, int>> FindCollisions(const Scene& scene, const SceneState& state) {
  return collision::FindCollisions(scene.collision(), state.X_WBody);
}

std::vector<const collision::Contact*> ContactsOn(const SceneState& state, int body) {
  std::vector<const collision::Contact*> on;
  for (const auto& contact : state.contacts)
    if (contact.body == body) on.push_back(&contact);
  return on;
}

}  // namespace graspsim::motion
