#include "render_command.h"

#include <cstdio>

#include "graspsim/common/error.h"
#include "graspsim/render_offscreen/png_file.h"
#include "text_units.h"

namespace graspsim::cli {

void ParseRenderSize(const std::string& text, RenderJob* job) {
  int width = 0, height = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &rest) != 3 ||
      (x != 'x' && x != 'X'))
    throw InputError(InputLocation{"", 0, "--size"},
                     "\"" + text + "\" is not a size WIDTHxHEIGHT in pixels (e.g. 800x600)");
  job->width = width;
  job->height = height;
}

CLI::App* AddRenderCommand(CLI::App& app, RenderCommandOptions* options) {
  CLI::App* command = app.add_subcommand(
      "render",
      "Draw a world to a PNG without a display (OSMesa); with --grasp, the grasp's "
      "friction cones, worst-case disturbance wrench and wrench-space projections");
  RenderJob& job = options->job;
  command->add_option("WORLD", job.file, "World file (or a robot or body file)")->required();
  command->add_option("-o,--output", options->output, "The PNG to write")->required();
  command->add_option("--size", options->size, "Image size in pixels, WIDTHxHEIGHT (800x600)");
  command->add_option("--camera", options->camera,
                      "Camera pose \"(qx qy qz qw)[x y z]\": Inventor's quaternion order, mm; "
                      "it looks along its -z with +y up (default: the world's camera)");
  command->add_flag("--view-all", job.view_all,
                    "Frame everything, even when the world has a camera");
  command->add_flag("--grasp", job.grasp,
                    "Approach and auto-grasp with the world's hand first, then draw the contacts' "
                    "friction cones, the worst-case disturbance wrench and the quality");
  command->add_option("--hand", job.hand, "With --grasp: the hand (default: the first)");
  command->add_option("--material", job.material,
                      "With --grasp: set the material of every body of the hand");
  command->add_option("--approach", job.approach_mm,
                      "With --grasp: first move the hand up to MM mm along its approach "
                      "direction (default 0)");
  command->add_option("--projection", job.projections,
                      "With --grasp: draw a 3-D projection of the grasp wrench space in an "
                      "inset: force (torques 0) or torque (forces 0); may be given twice");
  command->add_option("--models-root", job.models_root, "Folder holding models/")
      ->check(CLI::ExistingDirectory);
  return command;
}

void RunRenderCommand(const RenderCommandOptions& options, std::ostream& out) {
  RenderJob job = options.job;
  ParseRenderSize(options.size, &job);
  if (!options.camera.empty()) job.X_WCamera = ParseCameraText(options.camera, "--camera");
  const RenderOutcome outcome = RunRenderJob(job);
  render_offscreen::WritePng(outcome.image, options.output);
  std::string line = options.output + ": " + std::to_string(job.width) + "x" +
                     std::to_string(job.height) + ", " +
                     Count(outcome.snapshot.meshes.size(), "body", "bodies") + ", " +
                     Count(outcome.contacts, "contact", "contacts");
  if (outcome.quality)
    line += outcome.quality->force_closure ? ", epsilon " + Number(outcome.quality->epsilon)
                                           : ", not force closure";
  if (outcome.quality && outcome.quality->volume)
    line += ", volume " + Number(*outcome.quality->volume);
  if (!outcome.grasp_error.empty()) line += " (grasp: " + outcome.grasp_error + ")";
  out << line << "\n" << std::flush;
}

}  // namespace graspsim::cli
