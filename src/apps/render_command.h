// The `render` subcommand: a world (optionally after a grasp, with its friction cones, worst-case
// wrench and wrench-space projections) to a PNG, without a display.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "render_job.h"

namespace graspsim::cli {

struct RenderCommandOptions {
  RenderJob job;
  std::string output;
  std::string size = "800x600";
  std::string camera;  ///< "(qx qy qz qw)[x y z]", mm; empty: the world's camera
};

/// Declares `render WORLD -o OUT.png [--size WxH] [--camera "(qx qy qz qw)[x y z]" | --view-all]
/// [--grasp [--hand NAME] [--material NAME] [--approach MM] [--projection force|torque]...]
/// [--models-root DIR]` on `app`.
CLI::App* AddRenderCommand(CLI::App& app, RenderCommandOptions* options);

/// Reads --size "WIDTHxHEIGHT" into job->width and job->height (checked later by RunRenderJob).
/// Throws InputError naming --size when it is not two numbers with an x between.
void ParseRenderSize(const std::string& text, RenderJob* job);

/// Renders and writes the PNG (atomically), then one line saying what was drawn. Throws
/// InputError for bad input or an unwritable output, before the file is touched.
void RunRenderCommand(const RenderCommandOptions& options, std::ostream& out);

}  // namespace graspsim::cli
