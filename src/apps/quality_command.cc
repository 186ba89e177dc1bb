#include "quality_command.h"

#include "contacts_file.h"
#include "graspsim/grasp/grasp_quality.h"
#include "quality_json.h"
#include "text_units.h"

namespace graspsim::cli {

CLI::App* AddQualityCommand(CLI::App& app, QualityCommandOptions* options) {
  CLI::App* command = app.add_subcommand(
      "quality", "Grasp quality of contacts given in a JSON file: force closure, epsilon, volume");
  command
      ->add_option("CONTACTS", options->file,
                   "JSON file {\"contacts\": [{\"position\": [x, y, z], \"normal\": [nx, ny, nz] "
                   "(into the object), \"mu\": mu}], \"torque_origin\": [x, y, z], "
                   "\"max_radius\": r, \"cone_edges\": m}")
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
  command->add_flag("!--no-volume", options->volume,
                    "Skip the volume: force closure and epsilon from the support search, without "
                    "building the hull (much faster; Linf then needs no point list)");
  command->add_flag("--json", options->json, "Print one JSON object instead of a summary");
  return command;
}

void RunQualityCommand(const QualityCommandOptions& options, std::ostream& out) {
  const ContactsFile input = ReadContactsFile(options.file);
  grasp::GraspQualityOptions quality_options;
  quality_options.cone_edges = options.cone_edges ? *options.cone_edges
                               : input.cone_edges ? *input.cone_edges
                                                  : 8;
  quality_options.space.norm =
      options.gws == "Linf" ? grasp::WrenchSpaceNorm::kLinf : grasp::WrenchSpaceNorm::kL1;
  quality_options.space.volume = options.volume;
  const grasp::GraspQuality quality = grasp::EvaluateGrasp(input.grasp, quality_options);

  if (options.json) {
    const Json head = {{"file", options.file},
                       {"gws", grasp::ToString(quality_options.space.norm)},
                       {"cone_edges", quality_options.cone_edges},
                       {"contacts", input.grasp.contacts.size()}};
    out << DumpDocument(QualityJson(quality, head)) << std::flush;
    return;
  }
  std::string worst;
  for (int i = 0; i < 6; ++i) worst += (i == 0 ? "" : ", ") + Number(quality.worst_wrench[i]);
  out << options.file << ": " << Count(input.grasp.contacts.size(), "contact", "contacts") << ", "
      << grasp::ToString(quality_options.space.norm) << " wrench space with "
      << quality_options.cone_edges << " cone edges: " << QualityText(quality) << "\n"
      << "  " << quality.points << (quality.method == "search" ? " support points, " : " points, ")
      << quality.facets << " facets";
  if (quality.facets > 0) out << "; worst-case wrench direction (" << worst << ")";
  out << "\n" << std::flush;
}

}  // namespace graspsim::cli
