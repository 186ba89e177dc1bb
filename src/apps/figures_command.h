// The `figures` subcommand: regenerates the paper's figures (paper_figures.h) as PNGs with a
// manifest, figures.json, that says what each one shows and where from, so that a test can find
// the object and the hands in the pixels.
#pragma once

#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

namespace graspsim::cli {

struct FiguresCommandOptions {
  std::string output = "docs/figures";
  std::string size = "800x600";
  std::string worlds = "worlds";  ///< the source tree's worlds/, relative to the current folder
  std::string models_root;
};

/// Declares `figures [-o DIR] [--size WxH] [--worlds DIR] [--models-root DIR]` on `app`.
CLI::App* AddFiguresCommand(CLI::App& app, FiguresCommandOptions* options);

/// Renders every figure into options.output (made if missing), each PNG written atomically,
/// then figures.json; one line per figure on `out`. Throws InputError for bad input.
void RunFiguresCommand(const FiguresCommandOptions& options, std::ostream& out);

}  // namespace graspsim::cli
