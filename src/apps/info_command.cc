#include "info_command.h"

#include <sstream>

#include "graspsim/io/graspit_files.h"
#include "info_report.h"
#include "json_output.h"
#include "json_values.h"
#include "text_output.h"

namespace graspsim::cli {

CLI::App* AddInfoCommand(CLI::App& app, InfoCommandOptions* options) {
  CLI::App* info = app.add_subcommand(
      "info", "Load a GraspIt! robot, body or world file and print what it holds");
  info->add_option("FILE", options->file, "Robot, body or world file (XML or legacy format)")
      ->required();
  info->add_flag("--json", options->json,
                 "Print one JSON object in SI units (m, rad, kg) instead of a summary");
  info->add_option("--models-root", options->models_root,
                   "Folder holding models/, against which world files resolve their paths "
                   "(default: $GRASPIT, else the nearest folder above FILE holding models/)")
      ->check(CLI::ExistingDirectory);
  return info;
}

void RunInfoCommand(const InfoCommandOptions& options, std::ostream& out) {
  io::LoadOptions load_options;
  load_options.models_root = options.models_root;
  const InfoReport report = MakeInfoReport(options.file, load_options);

  std::ostringstream text;
  if (options.json) {
    text << DumpDocument(ToJson(report));
  } else {
    WriteText(report, text);
  }
  out << text.str() << std::flush;
}

}  // namespace graspsim::cli
