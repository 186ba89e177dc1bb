#include "grasp_forces_report.h"

#include "text_units.h"
#include "trial_quality.h"

namespace graspsim::cli {
namespace {

std::string TorqueText(double value, bool prismatic) {
  return Number(value) + (prismatic ? " N" : " N·m");
}

}  // namespace

ForcesReport MakeForcesReport(const motion::Scene& scene, int hand, int object,
                              const motion::GraspTrialResult& result) {
  ForcesReport report;
  const auto& model = *scene.world().robots.at(hand).model;
  report.contacts = motion::HandContactsOf(scene, hand, result.object_contacts);
  report.kinematics = motion::CalcTrialGraspKinematics(scene, hand, object, result);
  report.external =
      grasp::WeightWrench(scene.world().bodies.at(object).model->mass_properties.mass);
  for (const auto& dof : model.dofs) {
    report.max_effort.push_back(dof.max_effort);
    report.prismatic.push_back(dof.prismatic);
  }
  grasp::GraspForceOptions options;
  options.cone_edges = kTrialConeEdges;
  report.forces =
      grasp::OptimiseGraspForces(report.kinematics, report.external, report.max_effort, options);
  report.manipulability = grasp::CalcManipulability(report.kinematics.G, report.kinematics.J_h);
  return report;
}

Json ForcesJson(const ForcesReport& report) {
  const auto& f = report.forces;
  const bool optimal = f.status == grasp::GraspForceStatus::kOptimal;
  Json contacts = Json::array();
  for (size_t i = 0; i < report.contacts.size(); ++i) {
    const auto& link = report.contacts[i].link;
    Json entry = {{"chain", link.chain < 0 ? Json(nullptr) : Json(link.chain)},
                  {"link", link.chain < 0 ? Json(nullptr) : Json(link.link)},
                  {"position", ToJson(report.kinematics.p_W[i])}};
    if (optimal) {
      entry["force_contact_frame"] = ToJson(f.contact_forces[i]);
      entry["force"] = ToJson(report.kinematics.R_WC[i] * f.contact_forces[i]);
    }
    contacts.push_back(entry);
  }
  const auto& m = report.manipulability;
  Json manipulability = {{"index", m.index},
                         {"grasp_map_rank", m.grasp_map_rank},
                         {"hand_jacobian_rank", m.hand_jacobian_rank},
                         {"fully_actuated", m.fully_actuated},
                         {"compatible_dimension", m.compatible_dimension},
                         {"controllable_directions", m.controllable_directions},
                         {"singular_values", std::vector<double>(m.singular_values.data(),
                                                                 m.singular_values.data() +
                                                                     m.singular_values.size())}};
  Json torques = nullptr;
  if (optimal)
    torques =
        std::vector<double>(f.dof_torques.data(), f.dof_torques.data() + f.dof_torques.size());
  return {
      {"status", grasp::ToString(f.status)},
      {"optimal", optimal},
      {"message", f.message},
      {"external_wrench", std::vector<double>(report.external.data(), report.external.data() + 6)},
      {"cone_edges", kTrialConeEdges},
      {"contacts", contacts},
      {"max_normal_force", optimal ? Json(f.max_normal_force) : Json(nullptr)},
      {"dof_torques", torques},
      {"max_effort", report.max_effort},
      {"residual", optimal ? Json(f.residual) : Json(nullptr)},
      {"solve_ms", 1e3 * f.solve_seconds},
      {"manipulability", manipulability}};
}

std::string ForcesText(const ForcesReport& report) {
  const auto& f = report.forces;
  std::string text = "  grasp forces against the object's weight (" + Number(-report.external(2)) +
                     " N, " + std::to_string(kTrialConeEdges) + "-edge friction pyramids): ";
  if (f.status != grasp::GraspForceStatus::kOptimal) {
    text +=
        std::string(grasp::ToString(f.status)) + (f.message.empty() ? "" : ": " + f.message) + "\n";
  } else {
    text += "largest normal force " + Number(f.max_normal_force) + " N, equilibrium residual " +
            Number(f.residual) + ", solved in " + Number(1e3 * f.solve_seconds) + " ms\n";
    for (size_t i = 0; i < report.contacts.size(); ++i) {
      const auto& link = report.contacts[i].link;
      const std::string where = link.chain < 0 ? std::string("palm")
                                               : "finger " + std::to_string(link.chain) +
                                                     ", link " + std::to_string(link.link);
      const math::Vector3& fc = f.contact_forces[i];
      text += "    " + where + ": normal " + Number(fc.z()) + " N, tangential " +
              Number(fc.head<2>().norm()) + " N, world " +
              PlainVector(WithoutRoundingNoise(math::Vector3(report.kinematics.R_WC[i] * fc))) +
              " N\n";
    }
    text += "    DOF torques:";
    for (int d = 0; d < f.dof_torques.size(); ++d)
      text += std::string(d == 0 ? " " : ", ") + TorqueText(f.dof_torques(d), report.prismatic[d]) +
              (report.max_effort[d] > 0
                   ? " (max " + TorqueText(report.max_effort[d], report.prismatic[d]) + ")"
                   : " (no limit)");
    text += "\n";
  }
  const auto& m = report.manipulability;
  text += "  manipulability: index " + Number(m.index) + " (grasp map rank " +
          std::to_string(m.grasp_map_rank) + ", hand Jacobian rank " +
          std::to_string(m.hand_jacobian_rank) + " of " +
          std::to_string(report.kinematics.J_h.rows()) + " contact rows, " +
          std::to_string(m.controllable_directions) + " of 6 object directions controllable)\n";
  return text;
}

}  // namespace graspsim::cli
