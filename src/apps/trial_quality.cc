#include "trial_quality.h"

#include "graspsim/common/error.h"
#include "graspsim/grasp/object_grasp.h"

namespace graspsim::cli {

namespace {

/// The model of collision body `body`: a world body, a robot's palm or link, or a mount piece.
const multibody::BodyModel* ModelOf(const motion::Scene& scene, int body) {
  const collision::BodyRef& ref = scene.collision().ref(body);
  const multibody::WorldModel& world = scene.world();
  switch (ref.kind) {
    case collision::BodyRef::Kind::kWorldBody:
      return world.bodies.at(ref.index).model.get();
    case collision::BodyRef::Kind::kRobotPalm:
      return &world.robots.at(ref.index).model->palm;
    case collision::BodyRef::Kind::kRobotLink:
      return &world.robots.at(ref.index).model->chains.at(ref.chain).links.at(ref.link).body;
    case collision::BodyRef::Kind::kMount:
      return world.connections.at(ref.index).mount.get();
  }
  return nullptr;
}

}  // namespace

motion::TrialQualityHook MakeTrialQualityHook(int object, bool volume, bool soft_fingers) {
  return
      [object, volume, soft_fingers](const motion::Scene& scene, motion::GraspTrialResult* result) {
        grasp::GraspQualityOptions options;
        options.cone_edges = kTrialConeEdges;
        options.space.norm = grasp::WrenchSpaceNorm::kL1;
        options.space.volume = volume;
        try {
          // The object does not move during a trial: it stands where the world puts it.
          const auto& model = *scene.world().bodies.at(object).model;
          const auto& X_WB = scene.initial_state().X_WBody.at(object);
          grasp::GraspContacts grasp;
          if (soft_fingers) {
            std::vector<grasp::TouchingBody> fingers;
            for (const collision::Contact& contact : result->object_contacts)
              fingers.push_back(
                  {ModelOf(scene, contact.other), result->X_WCollisionBody.at(contact.other)});
            grasp = grasp::ObjectGraspFromContacts(result->object_contacts, model, X_WB, fingers,
                                                   grasp::SoftFingerOptions{});
          } else {
            grasp = grasp::ObjectGraspFromContacts(result->object_contacts, model, X_WB);
          }
          result->quality = grasp::EvaluateGrasp(grasp, options);
        } catch (const InputError& error) {
          grasp::GraspQuality quality;
          quality.problem = error.what();
          result->quality = quality;
        }
      };
}

}  // namespace graspsim::cli
