#include "trial_quality.h"

#include "graspsim/common/error.h"
#include "graspsim/grasp/object_grasp.h"

namespace graspsim::cli {

motion::TrialQualityHook MakeTrialQualityHook(int object, bool volume) {
  return [object, volume](const motion::Scene& scene, motion::GraspTrialResult* result) {
    grasp::GraspQualityOptions options;
    options.cone_edges = kTrialConeEdges;
    options.space.norm = grasp::WrenchSpaceNorm::kL1;
    options.space.volume = volume;
    try {
      // The object does not move during a trial: it stands where the world puts it.
      const auto grasp = grasp::ObjectGraspFromContacts(result->object_contacts,
                                                        *scene.world().bodies.at(object).model,
                                                        scene.initial_state().X_WBody.at(object));
      result->quality = grasp::EvaluateGrasp(grasp, options);
    } catch (const InputError& error) {
      grasp::GraspQuality quality;
      quality.problem = error.what();
      result->quality = quality;
    }
  };
}

}  // namespace graspsim::cli
