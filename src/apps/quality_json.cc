#include "quality_json.h"

#include "text_units.h"

namespace graspsim::cli {

Json QualityJson(const grasp::GraspQuality& quality, Json head) {
  Json worst = Json::array();
  for (int i = 0; i < 6; ++i) worst.push_back(quality.worst_wrench[i]);
  head["force_closure"] = quality.force_closure;
  head["epsilon"] = quality.epsilon;
  head["volume"] = quality.volume ? Json(*quality.volume) : Json(nullptr);
  head["worst_wrench"] = worst;
  head["facets"] = quality.facets;
  head["points"] = quality.points;
  head["method"] = quality.method;
  head["epsilon_upper_bound"] =
      quality.epsilon_upper_bound ? Json(*quality.epsilon_upper_bound) : Json(nullptr);
  return head;
}

std::string QualityText(const grasp::GraspQuality& quality) {
  std::string text = quality.force_closure ? "force closure, epsilon " + Number(quality.epsilon)
                                           : std::string("not force closure");
  if (!quality.problem.empty()) text += " (" + quality.problem + ")";
  if (quality.volume) text += ", volume " + Number(*quality.volume);
  return text;
}

}  // namespace graspsim::cli
