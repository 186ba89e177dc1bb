#include "paper_figures.h"

namespace graspsim::cli {
namespace {

// Every hand starts 250 mm back from the mug along its approach direction (the worlds put it
// there), as `graspsim-cli grasp WORLD --approach 250` does.
constexpr double kApproachMm = 250;

// The mug stands at the origin, z up, and the hands come from −y. Looking down from 0.5 m
// shows the fingers wrapped around the mug; from +x at the mug's mid-height the fingers' side.
const char* const kMugTop = "(0 0 0 1)[0 -20 500]";
const char* const kMugSide = "(0.5 0.5 0.5 0.5)[500 0 60]";
// The DLR's thumb and fingers close on the far side of the mug: seen from above its handle,
// the fingertips, their cones and the worst-case arrows (through the glass) all show.
const char* const kDlrMug = "(0.074446 -0.357936 -0.911272 0.189533)[-120 200 320]";
// The gripper's jaws from above the handle, both jaws and their contacts in view.
const char* const kGripperMug = "(0.146824 -0.422008 -0.844945 0.293972)[-190 190 270]";
// The world's own camera looks down on the row from 3 m: the hands come out tiny. From lower
// and nearer, aimed between the row of hands and the arms behind, the whole library still fits.
const char* const kLibrary = "(0.594102 0 0 0.804390)[0 -2600 1500]";

RenderJob View(const std::string& world, const char* camera = nullptr) {
  RenderJob job;
  job.file = world;
  if (camera) job.X_WCamera = ParseCameraText(camera, "figure camera");
  return job;
}

RenderJob Grasp(const std::string& world, const char* camera, std::vector<std::string> projections,
                const std::string& material = "") {
  RenderJob job = View(world, camera);
  job.grasp = true;
  job.approach_mm = kApproachMm;
  job.material = material;
  job.projections = std::move(projections);
  return job;
}

PaperFigure Figure(std::string file, std::string number, std::string caption, RenderJob job) {
  PaperFigure figure;
  figure.file = std::move(file);
  figure.paper_figure = std::move(number);
  figure.world = job.file;
  figure.caption = std::move(caption);
  figure.job = std::move(job);
  return figure;
}

}  // namespace

std::vector<PaperFigure> PaperFigures() {
  const std::vector<std::string> both{"force", "torque"};
  return {
      Figure("fig02_robot_library.png", "Fig. 2",
             "The robot library: the hands and arms GraspSim models, side by side.",
             View("robot_library.xml", kLibrary)),
      Figure("fig03_obelix_livingroom.png", "Fig. 3",
             "Obelix (a Nomadic XR4000 base carrying a Puma 560 with a Barrett hand) in the "
             "living room, seen from the world's own camera.",
             View("obelix_livingroom.xml")),
      Figure("fig09_barrett_mug_top.png", "Fig. 9",
             "The Barrett hand (plastic fingers) grasping the mug, seen from above, with the "
             "force and torque projections of the grasp wrench space. Plastic on glass "
             "(µ = 0.2) is not force closure: the projections lie to one side of the origin "
             "instead of around it, and there is no worst-case wrench to draw.",
             Grasp("barrett_mug.xml", kMugTop, both)),
      Figure("fig10_barrett_mug_side.png", "Fig. 10",
             "The same grasp from the side, with the same projections.",
             Grasp("barrett_mug.xml", kMugSide, both)),
      Figure("fig11_barrett_mug_rubber.png", "Fig. 11",
             "The same grasp with rubber fingers (µ = 1 on glass): force closure, the "
             "projections contain the origin, and the purple arrows are the worst-case "
             "disturbance force and torque.",
             Grasp("barrett_mug.xml", kMugTop, both, "rubber")),
      Figure("fig12_dlr_mug.png", "Fig. 12",
             "The DLR hand grasping the mug, seen from above its handle, with the force and "
             "torque projections of the grasp wrench space and the worst-case disturbance "
             "force and torque (purple).",
             Grasp("dlr_mug.xml", kDlrMug, both)),
      Figure("fig13_gripper_mug.png", "Fig. 13",
             "The large parallel-jaw gripper closed on the mug, its two jaws against the glass.",
             Grasp("gripper_mug.xml", kGripperMug, {})),
  };
}

}  // namespace graspsim::cli
