#include "graspsim/motion/scene.h"

#include <algorithm>
#include <cmath>

namespace graspsim::motion {
namespace {

using collision::BodyRef;

double MaxNorm(const geometry::TriangleMesh& mesh) {
  double r = 0;
  for (const auto& p : mesh.vertices) r = std::max(r, p.norm());
  return r;
}

// Largest |d| a joint's DH translation along z can take.
double MaxAbsD(const multibody::JointModel& joint) {
  if (joint.type == multibody::JointType::kRevolute) return std::abs(joint.d);
  return std::max(std::abs(joint.min_value + joint.offset),
                  std::abs(joint.max_value + joint.offset));
}

// θ turns about the last joint's axis and so changes no distance to it: that joint's term is
// exact. Points of the link reach an earlier joint's axis no farther than the last joint's frame
// origin plus the DH lengths in between, whatever the joints between do.
std::vector<Scene::JointMotion> LinkJointMotions(const multibody::ChainModel& chain, int link) {
  const int last = chain.links[link].last_joint;
  const auto& joint = chain.joints[last];
  const bool last_revolute = joint.type == multibody::JointType::kRevolute;
  // Link frame ← frame before the last joint, without θ (and without d when it varies).
  const math::RigidTransform X_PreLink =
      math::CalcDhTransform(0, last_revolute ? joint.d : 0, joint.a, joint.alpha);
  const math::RigidTransform X_LinkPre = X_PreLink.inverse();
  std::vector<Scene::JointMotion> motions(last + 1);
  double slack = last_revolute ? 0 : MaxAbsD(joint);
  for (int j = last; j >= 0; --j) {
    auto& motion = motions[j];
    motion.prismatic = chain.joints[j].type == multibody::JointType::kPrismatic;
    motion.rotation.point_B = X_LinkPre.translation();
    motion.rotation.axis_B = X_LinkPre.linear().col(2);
    motion.rotation.about_axis = j == last;
    if (j < last) slack += std::hypot(chain.joints[j].a, MaxAbsD(chain.joints[j]));
    motion.rotation.slack = j == last ? 0 : slack;
  }
  return motions;
}

}  // namespace

Scene::Scene(multibody::World world) : world_(std::move(world)), collision_(world_.model) {
  multibody::ValidateWorld(world_);
  const auto& model = world_.model;
  for (size_t b = 0; b < model.bodies.size(); ++b)
    world_body_.push_back(collision_.FindBody({BodyRef::Kind::kWorldBody, static_cast<int>(b)}));
  const int robots = static_cast<int>(model.robots.size());
  link_body_.resize(robots);
  joint_motions_.resize(robots);
  for (int r = 0; r < robots; ++r) {
    const auto& robot = *model.robots[r].model;
    palm_body_.push_back(collision_.FindBody({BodyRef::Kind::kRobotPalm, r, -1, 0}));
    link_body_[r].resize(robot.chains.size());
    joint_motions_[r].resize(robot.chains.size());
    for (size_t c = 0; c < robot.chains.size(); ++c)
      for (size_t l = 0; l < robot.chains[c].links.size(); ++l) {
        link_body_[r][c].push_back(collision_.FindBody(
            {BodyRef::Kind::kRobotLink, r, static_cast<int>(c), static_cast<int>(l)}));
        joint_motions_[r][c].push_back(LinkJointMotions(robot.chains[c], static_cast<int>(l)));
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

  body_model_.resize(bodies);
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
    body_model_[b] = body;
    mesh_radius_[b] = MaxNorm(*body->mesh);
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
    // No exact distance first: the proximity search inside FindContacts finds nothing for a
    // pair farther apart than the threshold and gives up on an interpenetrating one.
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
