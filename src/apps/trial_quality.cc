#include "trial_quality.h"

#include "graspsim/common/error.h"
#include "graspsim/grasp/object_grasp.h"

namespace graspsim::cli {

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
                  {&scene.body_model(contact.other), result->X_WCollisionBody.at(contact.other)});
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
