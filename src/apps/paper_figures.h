// The paper's figures (Miller & Allen 2004) as `figures` regenerates them into docs/figures/:
// which world, which grasp and which view each one is, and what its caption says. Kept apart from
// the command so that the list reads as the figures, not as code.
#pragma once

#include <string>
#include <vector>

#include "render_job.h"

namespace graspsim::cli {

struct PaperFigure {
  std::string file;          ///< the PNG's name, e.g. "fig09_barrett_mug_top.png"
  std::string paper_figure;  ///< "Fig. 9"
  std::string world;         ///< the world's file name inside worlds/, e.g. "barrett_mug.xml"
  std::string caption;
  /// What to draw; job.file is the world's name alone until the command puts it in --worlds.
  RenderJob job;
};

/// Every figure, in the paper's order. Each one has an explicit camera or a world with a camera,
/// so the manifest can say where it was seen from.
std::vector<PaperFigure> PaperFigures();

}  // namespace graspsim::cli
