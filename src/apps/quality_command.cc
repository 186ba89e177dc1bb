#include "quality_command.h"

#include <optional>

#include "contacts_file.h"
#include "graspsim/grasp/grasp_quality.h"
#include "projection_output.h"
#include "quality_json.h"
#include "text_units.h"

namespace graspsim::cli {

CLI::App* AddQualityCommand(CLI::App& app, QualityCommandOptions* options) {
  CLI::App* command = app.add_subcommand(
      "quality", "Grasp quality of contacts given in a JSON file: force closure, epsilon, volume");
  command
      ->add_option("CONTACTS", options->file,
                   "JSON file {\"contacts\": [{\"position\": [x, y, z], \"normal\": [nx, ny, nz] "
                   "(into the object), \"mu\": mu, \"torsion\": t (optional)}], "
                   "\"torque_origin\": [x, y, z], \"max_radius\": r, \"cone_edges\": m, "
                   "\"task_wrenches\" or \"task_ellipsoid\" (optional)}")
      ->required();
  command
      ->add_option("--gws", options->gws,
                   "Grasp wrench space: L1 (hull of the contact wrenches, default) or Linf "
                   "(hull of their Minkowski sum)")
      ->check(CLI::IsMember({"L1", "Linf"}));
  command
      ->add_option("--edges", options->cone_edges,
                   "Friction pyramid edges per contact (default: the file's cone_edges, else 8)")
      ->check(CLI::Range(1, 100));
  command->add_flag("--soft-fingers", options->soft_fingers,
                    "Contacts with a \"torsion\" are soft fingers: 20-edge friction ellipsoids "
                    "with that torsional friction limit (torque per unit normal force, a length)");
  command
      ->add_option("--projection", options->projection,
                   "Also slice the wrench space in 3-D: force (torques fixed at 0) or torque "
                   "(forces fixed at 0)")
      ->check(CLI::IsMember({"force", "torque"}));
  command->add_option("--fix", options->fix,
                      "Also slice the wrench space in 3-D, fixing three coordinates, e.g. "
                      "tx=0,ty=0,tz=0.1 (of fx fy fz tx ty tz, torques divided by max_radius)");
  command->add_flag("!--no-volume", options->volume,
                    "Skip the volume: force closure and epsilon from the support search, without "
                    "building the hull (much faster; Linf then needs no point list)");
  command->add_flag("--json", options->json, "Print one JSON object instead of a summary");
  return command;
}

void RunQualityCommand(const QualityCommandOptions& options, std::ostream& out) {
  ContactsFile input = ReadContactsFile(options.file);
  std::optional<grasp::WrenchSlice> slice;
  if (!options.projection.empty() || !options.fix.empty())
    slice = ParseWrenchSlice(options.projection, options.fix);
  int soft = 0;
  if (options.soft_fingers)
    for (std::size_t i = 0; i < input.torsions.size(); ++i) {
      input.grasp.contacts[i].torsion = input.torsions[i];
      soft += input.torsions[i] > 0 ? 1 : 0;
    }
  grasp::GraspQualityOptions quality_options;
  quality_options.cone_edges = options.cone_edges ? *options.cone_edges
                               : input.cone_edges ? *input.cone_edges
                                                  : 8;
  quality_options.space.norm =
      options.gws == "Linf" ? grasp::WrenchSpaceNorm::kLinf : grasp::WrenchSpaceNorm::kL1;
  quality_options.space.volume = options.volume;
  // A slice or a task wrench space needs the hull's facets; ε and force closure alone do not.
  const bool needs_hull = slice || input.task_wrenches || input.task_ellipsoid;
  std::optional<grasp::WrenchSpace> space;
  grasp::GraspQuality quality;
  if (needs_hull) {
    space = grasp::BuildWrenchSpace(
        grasp::CalcGraspWrenches(input.grasp, quality_options.cone_edges), quality_options.space);
    quality = grasp::CalcGraspQuality(*space);
  } else {
    quality = grasp::EvaluateGrasp(input.grasp, quality_options);
  }
  std::optional<grasp::WrenchProjection> projection;
  if (slice) projection = grasp::ProjectWrenchSpace(*space, *slice);
  std::optional<grasp::TaskWrenchQuality> task_points, task_ellipsoid;
  if (input.task_wrenches) task_points = grasp::CalcTaskWrenchQuality(*space, *input.task_wrenches);
  if (input.task_ellipsoid)
    task_ellipsoid = grasp::CalcTaskWrenchQuality(*space, *input.task_ellipsoid);

  if (options.json) {
    const Json head = {{"file", options.file},
                       {"gws", grasp::ToString(quality_options.space.norm)},
                       {"cone_edges", quality_options.cone_edges},
                       {"contacts", input.grasp.contacts.size()},
                       {"soft_fingers", soft}};
    Json document = QualityJson(quality, head);
    if (task_points) document["task_wrenches_scale"] = TaskScaleJson(*task_points);
    if (task_ellipsoid) document["task_ellipsoid_scale"] = TaskScaleJson(*task_ellipsoid);
    if (projection) document["projection"] = ProjectionJson(*projection);
    out << DumpDocument(document) << std::flush;
    return;
  }
  std::string worst;
  for (int i = 0; i < 6; ++i) worst += (i == 0 ? "" : ", ") + Number(quality.worst_wrench[i]);
  out << options.file << ": " << Count(input.grasp.contacts.size(), "contact", "contacts") << ", "
      << grasp::ToString(quality_options.space.norm) << " wrench space with "
      << quality_options.cone_edges << " cone edges" << (soft > 0 ? " (20 for soft fingers)" : "")
      << ": " << QualityText(quality) << "\n"
      << "  " << quality.points << (quality.method == "search" ? " support points, " : " points, ")
      << quality.facets << " facets";
  if (quality.facets > 0) out << "; worst-case wrench direction (" << worst << ")";
  out << "\n";
  if (options.soft_fingers) out << "  " << Count(soft, "soft finger", "soft fingers") << "\n";
  if (task_points) out << "  task wrenches: " << TaskScaleText(*task_points) << "\n";
  if (task_ellipsoid) out << "  task ellipsoid: " << TaskScaleText(*task_ellipsoid) << "\n";
  if (projection) out << "  " << ProjectionText(*projection) << "\n";
  out << std::flush;
}

}  // namespace graspsim::cli
