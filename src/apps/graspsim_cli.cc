// graspsim-cli: GraspSim without a display. Exit codes: 0 success, 1 bad input, 2 bad usage.
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "batch_command.h"
#include "export_command.h"
#include "grasp_command.h"
#include "graspsim/common/error.h"
#include "graspsim/io/mesh_reader.h"
#include "graspsim/io_inventor/inventor_reader.h"
#include "info_command.h"
#include "quality_command.h"
#include "reach_command.h"
#ifdef GRASPSIM_HAS_RENDERER
#include "figures_command.h"
#include "render_command.h"
#endif

namespace {

constexpr int kExitBadInput = 1;
constexpr int kExitUsage = 2;

int ReportError(const std::string& message) {
  std::cerr << "graspsim-cli: error: " << message << std::endl;
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"GraspSim, a rebuild of the GraspIt! grasping simulator: command-line tools",
               "graspsim-cli"};
  app.set_version_flag("--version", "graspsim-cli " GRASPSIM_VERSION);
  app.require_subcommand(1);
  app.failure_message([](const CLI::App*, const CLI::Error& error) {
    return std::string("graspsim-cli: usage error: ") + error.what() +
           "\nRun 'graspsim-cli --help' for more information.\n";
  });
  graspsim::cli::InfoCommandOptions info_options;
  CLI::App* info = graspsim::cli::AddInfoCommand(app, &info_options);
  graspsim::cli::ExportCommandOptions export_options;
  CLI::App* export_command = graspsim::cli::AddExportCommand(app, &export_options);
  graspsim::cli::GraspCommandOptions grasp_options;
  CLI::App* grasp = graspsim::cli::AddGraspCommand(app, &grasp_options);
  graspsim::cli::BatchCommandOptions batch_options;
  CLI::App* batch = graspsim::cli::AddBatchCommand(app, &batch_options);
  graspsim::cli::QualityCommandOptions quality_options;
  CLI::App* quality = graspsim::cli::AddQualityCommand(app, &quality_options);
  graspsim::cli::ReachCommandOptions reach_options;
  CLI::App* reach = graspsim::cli::AddReachCommand(app, &reach_options);
#ifdef GRASPSIM_HAS_RENDERER
  graspsim::cli::RenderCommandOptions render_options;
  CLI::App* render = graspsim::cli::AddRenderCommand(app, &render_options);
  graspsim::cli::FiguresCommandOptions figures_options;
  CLI::App* figures = graspsim::cli::AddFiguresCommand(app, &figures_options);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help and --version end parsing with exit code 0; everything else is a usage error.
    return app.exit(error) == 0 ? 0 : kExitUsage;
  }

  try {
    // Readers are registered once, before anything reads a mesh (the registry is not locked).
    graspsim::io_inventor::RegisterInventorReaders(graspsim::io::MeshReaderRegistry::Global());
    if (info->parsed()) graspsim::cli::RunInfoCommand(info_options, std::cout);
    if (export_command->parsed()) graspsim::cli::RunExportCommand(export_options);
    if (grasp->parsed()) graspsim::cli::RunGraspCommand(grasp_options, std::cout);
    if (batch->parsed()) graspsim::cli::RunBatchCommand(batch_options, std::cout);
    if (quality->parsed()) graspsim::cli::RunQualityCommand(quality_options, std::cout);
    if (reach->parsed()) graspsim::cli::RunReachCommand(reach_options, std::cout);
#ifdef GRASPSIM_HAS_RENDERER
    if (render->parsed()) graspsim::cli::RunRenderCommand(render_options, std::cout);
    if (figures->parsed()) graspsim::cli::RunFiguresCommand(figures_options, std::cout);
#endif
    return 0;
  } catch (const graspsim::InputError& error) {
    return ReportError(error.what());
  } catch (const std::exception& error) {
    // Not expected from the loaders, and such messages rarely name the file: add it.
    std::string file = info->parsed()             ? info_options.file
                       : export_command->parsed() ? export_options.file
                       : grasp->parsed()          ? grasp_options.file
                       : quality->parsed()        ? quality_options.file
                       : reach->parsed()          ? reach_options.file
                                                  : batch_options.file;
#ifdef GRASPSIM_HAS_RENDERER
    if (render->parsed()) file = render_options.job.file;
#endif
    return ReportError(file.empty() ? error.what() : file + ": " + error.what());
  }
}
