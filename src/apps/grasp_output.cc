#include "grasp_output.h"

#include "quality_json.h"
#include "text_units.h"
#include "trial_json.h"
#include "trial_quality.h"

namespace graspsim::cli {
namespace {

const multibody::RobotModel& Hand(const GraspRun& run) {
  return *run.setup.scene.world().robots[run.setup.hand].model;
}

const std::string& ObjectName(const GraspRun& run) {
  return run.setup.scene.world().bodies[run.setup.object].model->name;
}

Json OptionalIndex(const std::optional<int>& index) { return index ? Json(*index) : Json(nullptr); }

Json ContactJson(const TrialContact& entry) {
  const collision::Contact& contact = *entry.on_object;
  return {{"hand_body", entry.hand_body},      {"chain", OptionalIndex(entry.chain)},
          {"link", OptionalIndex(entry.link)}, {"object_body", entry.object_body},
          {"position", ToJson(contact.p_W)},   {"hand_position", ToJson(contact.p_other_W)},
          {"normal", ToJson(contact.nhat_W)},  {"distance", contact.distance},
          {"mu_static", contact.mu_static},    {"mu_kinetic", contact.mu_kinetic}};
}

std::string DofValuesText(const multibody::RobotModel& hand, const std::vector<double>& values) {
  std::string text;
  for (size_t i = 0; i < values.size(); ++i)
    text += (i == 0 ? "" : ", ") + Value(values[i], hand.dofs.at(i).prismatic);
  return text;
}

std::string StatusText(const std::optional<motion::MotionStatus>& status) {
  return status ? motion::ToString(*status) : "not run";
}

std::string ContactText(const TrialContact& entry) {
  const collision::Contact& contact = *entry.on_object;
  std::string where = entry.hand_body;
  if (entry.chain)
    where +=
        " (finger " + std::to_string(*entry.chain) + ", link " + std::to_string(*entry.link) + ")";
  return where + ": at " + MillimetreVector(contact.p_W) + ", normal " +
         PlainVector(contact.nhat_W) + ", mu " + Number(contact.mu_static) + " (kinetic " +
         Number(contact.mu_kinetic) + "), gap " + Millimetres(contact.distance);
}

}  // namespace

Json GraspJson(const GraspRun& run) {
  const motion::GraspTrialResult& result = *run.report.result;
  Json contacts = Json::array();
  for (const auto& entry : run.report.contacts) contacts.push_back(ContactJson(entry));
  Json document = {{"file", run.file},
                   {"hand", Hand(run).name},
                   {"object", ObjectName(run)},
                   {"approach_distance", run.options.approach_distance},
                   {"contact_threshold", run.setup.scene.contact_threshold()},
                   {"ok", result.ok},
                   {"error", ErrorJson(result)},
                   {"approach", StatusJson(run.report.approach)},
                   {"autograsp", StatusJson(run.report.autograsp)},
                   {"palm_pose", PoseJson(result.X_WPalm)},
                   {"dofs", result.dof_values},
                   {"joints", JointsJson(result)},
                   {"contacts", contacts},
                   {"contacts_per_link", ContactsPerLinkJson(run.report)},
                   {"quality", TrialQualityJson(result)},
                   {"soft_fingers", run.soft_fingers},
                   {"time_ms", TimesJson(result)}};
  // Only with --forces: null when the trial failed (nothing to optimise).
  if (run.forces_asked) document["forces"] = run.forces ? ForcesJson(*run.forces) : Json(nullptr);
  return document;
}

std::string GraspText(const GraspRun& run) {
  const motion::GraspTrialResult& result = *run.report.result;
  const auto& hand = Hand(run);
  const std::string& object = ObjectName(run);
  std::string text = run.file + ": " + hand.name;
  if (result.ok)
    text += " grasps " + object + ": " + Count(run.report.contacts.size(), "contact", "contacts") +
            " on " + Count(run.report.contacts_per_link.size(), "link", "links") + " of " +
            Count(static_cast<size_t>(run.report.fingers_touching), "finger", "fingers") + "\n";
  else
    text += " does not grasp " + object + ": " + result.error + "\n";
  text += "Units: mm, degrees; positions in the world frame (--json gives SI units)\n";

  const double moved = (result.X_WPalm.translation() - run.start.X_WPalm.translation()).norm();
  if (run.options.approach_distance > 0)
    text += "  approach: " + StatusText(run.report.approach) + ", palm moved " +
            Millimetres(moved) + " of up to " + Millimetres(run.options.approach_distance) + "\n";
  else
    text += "  approach: none asked for (--approach 0)\n";
  text += "  auto-grasp: " + StatusText(run.report.autograsp) + "\n";
  text += "  palm " +
          Pose(result.X_WPalm.translation(), math::CanonicalQuaternion(result.X_WPalm)) + "\n";
  text += "  DOFs: " + DofValuesText(hand, result.dof_values) + "\n";
  text +=
      "  quality (L1, " +
      (run.soft_fingers ? std::string("soft fingers, 20 ellipsoid edges")
                        : std::to_string(kTrialConeEdges) + " cone edges") +
      "): " + (result.quality ? QualityText(*result.quality) : "not computed (the trial failed)") +
      "\n";
  text += "  time: approach " + Number(result.approach_ms) + " ms, auto-grasp " +
          Number(result.autograsp_ms) + " ms, quality " + Number(result.quality_ms) +
          " ms, total " + Number(result.total_ms) + " ms\n";
  if (run.forces) text += ForcesText(*run.forces);
  if (!run.report.contacts.empty())
    text += Count(run.report.contacts.size(), "contact", "contacts") + " on " + object +
            " (normals into the " + object + "):\n";
  for (const auto& entry : run.report.contacts) text += "  " + ContactText(entry) + "\n";
  return text;
}

}  // namespace graspsim::cli
