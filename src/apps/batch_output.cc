#include "batch_output.h"

#include <algorithm>

#include "quality_json.h"
#include "text_units.h"
#include "trial_json.h"
#include "trial_quality.h"

namespace graspsim::cli {
namespace {

Json ResultJson(size_t index, const TrialReport& report) {
  const motion::GraspTrialResult& result = *report.result;
  return {{"index", index},
          {"ok", result.ok},
          {"error", ErrorJson(result)},
          {"approach", StatusJson(report.approach)},
          {"autograsp", StatusJson(report.autograsp)},
          {"contacts", report.contacts.size()},
          {"contacts_per_link", ContactsPerLinkJson(report)},
          {"force_closure", result.quality ? Json(result.quality->force_closure) : Json(nullptr)},
          {"epsilon", result.quality ? Json(result.quality->epsilon) : Json(nullptr)},
          {"volume", result.quality && result.quality->volume ? Json(*result.quality->volume)
                                                              : Json(nullptr)},
          {"dofs", result.dof_values},
          {"joints", JointsJson(result)},
          {"palm_pose", PoseJson(result.X_WPalm)},
          {"time_ms", TimesJson(result)}};
}

int ForceClosureCount(const BatchRun& run) {
  return static_cast<int>(std::count_if(
      run.results.begin(), run.results.end(),
      [](const auto& result) { return result.quality && result.quality->force_closure; }));
}

int OkCount(const BatchRun& run) {
  return static_cast<int>(std::count_if(run.results.begin(), run.results.end(),
                                        [](const auto& result) { return result.ok; }));
}

/// Grasps per second of wall-clock time, none for an empty batch.
std::optional<double> GraspsPerSecond(const BatchRun& run) {
  if (run.results.empty() || !(run.wall_ms > 0)) return std::nullopt;
  return static_cast<double>(run.results.size()) / (run.wall_ms * 1e-3);
}

Json OptionalJson(const std::optional<double>& value) {
  return value ? Json(*value) : Json(nullptr);
}

std::string ResultLine(size_t index, const TrialReport& report) {
  const motion::GraspTrialResult& result = *report.result;
  std::string line = "  pose " + std::to_string(index) + ": ";
  if (result.ok)
    line += "ok, " + Count(report.contacts.size(), "contact", "contacts") + " on " +
            Count(report.contacts_per_link.size(), "link", "links") + " of " +
            Count(static_cast<size_t>(report.fingers_touching), "finger", "fingers");
  if (result.quality)
    line += ", " + QualityText(*result.quality);
  else
    line += "error: " + result.error;
  line += ";";
  if (report.approach) line += " approach " + Number(result.approach_ms) + " ms,";
  if (report.autograsp) line += " auto-grasp " + Number(result.autograsp_ms) + " ms,";
  if (result.quality) line += " quality " + Number(result.quality_ms) + " ms,";
  return line + " total " + Number(result.total_ms) + " ms\n";
}

}  // namespace

std::optional<double> MedianTotalMilliseconds(const BatchRun& run) {
  if (run.results.empty()) return std::nullopt;
  std::vector<double> times;
  for (const auto& result : run.results) times.push_back(result.total_ms);
  std::sort(times.begin(), times.end());
  const size_t middle = times.size() / 2;
  return times.size() % 2 == 1 ? times[middle] : (times[middle - 1] + times[middle]) / 2;
}

Json BatchJson(const BatchRun& run) {
  const auto& world = run.setup.scene.world();
  Json results = Json::array();
  for (size_t i = 0; i < run.reports.size(); ++i) results.push_back(ResultJson(i, run.reports[i]));
  const Json summary = {{"grasps", run.results.size()},
                        {"ok", OkCount(run)},
                        {"force_closure", ForceClosureCount(run)},
                        {"median_total_ms", OptionalJson(MedianTotalMilliseconds(run))},
                        {"grasps_per_second", OptionalJson(GraspsPerSecond(run))},
                        {"threads", run.threads},
                        {"wall_ms", run.wall_ms}};
  return {{"file", run.file},
          {"poses_file", run.poses_file},
          {"hand", world.robots[run.setup.hand].model->name},
          {"object", world.bodies[run.setup.object].model->name},
          {"approach_distance", run.options.approach_distance},
          {"contact_threshold", run.setup.scene.contact_threshold()},
          {"soft_fingers", run.soft_fingers},
          {"results", results},
          {"summary", summary}};
}

std::string BatchText(const BatchRun& run) {
  const auto& world = run.setup.scene.world();
  std::string text = run.file + ", " + run.poses_file + ": " +
                     world.robots[run.setup.hand].model->name + " on " +
                     world.bodies[run.setup.object].model->name + ", " +
                     Count(run.results.size(), "pose", "poses") + ", approach up to " +
                     Millimetres(run.options.approach_distance) + "\n";
  for (size_t i = 0; i < run.reports.size(); ++i) text += ResultLine(i, run.reports[i]);
  text += "Summary: " + std::to_string(OkCount(run)) + " of " +
          Count(run.results.size(), "grasp", "grasps") + " ok";
  if (const auto median = MedianTotalMilliseconds(run))
    text += ", median " + Number(*median) + " ms per grasp";
  if (const auto rate = GraspsPerSecond(run)) text += ", " + Number(*rate) + " grasps/s";
  text += " on " + Count(static_cast<size_t>(run.threads), "thread", "threads") + "; " +
          std::to_string(ForceClosureCount(run)) + " in force closure (L1, " +
          std::to_string(kTrialConeEdges) + " cone edges)\n";
  return text;
}

}  // namespace graspsim::cli
