#include "trial_json.h"

#include "quality_json.h"
#include "trial_quality.h"

namespace graspsim::cli {

Json StatusJson(const std::optional<motion::MotionStatus>& status) {
  return status ? Json(motion::ToString(*status)) : Json(nullptr);
}

Json ErrorJson(const motion::GraspTrialResult& result) {
  return result.ok ? Json(nullptr) : Json(result.error);
}

Json ContactsPerLinkJson(const TrialReport& report) {
  Json counts = Json::object();
  for (const auto& [name, count] : report.contacts_per_link) counts[name] = count;
  return counts;
}

Json TrialQualityJson(const motion::GraspTrialResult& result) {
  if (!result.quality) return nullptr;
  return QualityJson(*result.quality, {{"gws", "L1"}, {"cone_edges", kTrialConeEdges}});
}

Json JointsJson(const motion::GraspTrialResult& result) {
  Json chains = Json::array();
  for (const auto& chain : result.joint_values) chains.push_back(chain);
  return chains;
}

Json TimesJson(const motion::GraspTrialResult& result) {
  return {{"approach", result.approach_ms},
          {"autograsp", result.autograsp_ms},
          {"quality", result.quality_ms},
          {"total", result.total_ms}};
}

}  // namespace graspsim::cli
