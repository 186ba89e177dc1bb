#include "figures_command.h"

#include <filesystem>
#include <system_error>

#include "graspsim/common/error.h"
#include "graspsim/io/mesh_writer.h"
#include "graspsim/render_offscreen/png_file.h"
#include "json_values.h"
#include "paper_figures.h"
#include "render_command.h"
#include "text_units.h"

namespace graspsim::cli {
namespace {

namespace fs = std::filesystem;

// The centre of the mesh's axis-aligned box in the world: a point inside the body however it is
// shaped, so that the body's pixels surround its projection.
math::Vector3 WorldBoxCentre(const scene::MeshItem& item) {
  Eigen::AlignedBox3d box;
  for (const auto& v_B : item.mesh->vertices) box.extend(item.X_WB * v_B);
  return box.center();
}

// Points a test expects to see covered in the picture: the object and every palm (a hand's
// fingers may be thin, its palm is not).
Json Landmarks(const scene::SceneSnapshot& snapshot) {
  Json landmarks = Json::array();
  for (const scene::MeshItem& item : snapshot.meshes) {
    const bool object = item.kind == scene::MeshKind::kGraspable;
    if (!object && item.kind != scene::MeshKind::kRobotPalm) continue;
    if (!item.mesh || item.mesh->vertices.empty()) continue;
    landmarks.push_back(Json{{"name", item.name},
                             {"kind", object ? "object" : "palm"},
                             {"position", ToJson(WorldBoxCentre(item))}});
  }
  return landmarks;
}

Json CameraJson(const scene::CameraItem& camera) {
  const math::Quaternion q =
      camera.R_WC.w() < 0 ? math::Quaternion(-camera.R_WC.coeffs()) : camera.R_WC;
  return Json{{"position", ToJson(camera.p_W)},
              {"quaternion", Json::array({q.w(), q.x(), q.y(), q.z()})},
              {"height_angle", camera.height_angle},
              {"focal_distance", camera.focal_distance}};
}

Json QualityJson(const RenderOutcome& outcome) {
  if (!outcome.quality) return nullptr;
  const grasp::GraspQuality& quality = *outcome.quality;
  Json json{{"force_closure", quality.force_closure}, {"epsilon", quality.epsilon}};
  json["volume"] = quality.volume ? Json(*quality.volume) : Json(nullptr);
  return json;
}

Json ManifestEntry(const PaperFigure& figure, const RenderJob& job, const RenderOutcome& outcome) {
  Json entry{{"file", figure.file},
             {"paper_figure", figure.paper_figure},
             {"caption", figure.caption},
             {"world", "worlds/" + figure.world},
             {"width", job.width},
             {"height", job.height},
             {"camera", CameraJson(*outcome.snapshot.camera)},
             {"grasp", job.grasp},
             {"material", job.material},
             {"projections", job.projections},
             {"insets", outcome.snapshot.hulls.size()},
             {"contacts", outcome.contacts},
             {"indicators", !outcome.snapshot.arrows.empty()},
             {"quality", QualityJson(outcome)},
             {"grasp_error", outcome.grasp_error}};
  entry["landmarks"] = Landmarks(outcome.snapshot);
  return entry;
}

// Made only once a figure has rendered, so that bad input leaves no empty folder behind.
void MakeFolder(const fs::path& folder, const std::string& option_value) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (!fs::is_directory(folder))
    throw InputError(
        InputLocation{option_value, 0, "-o"},
        "cannot make the output folder" + (error ? ": " + error.message() : std::string()));
}

}  // namespace

CLI::App* AddFiguresCommand(CLI::App& app, FiguresCommandOptions* options) {
  CLI::App* command = app.add_subcommand(
      "figures",
      "Regenerate the paper's figures (Figs. 2, 3, 9-13) as PNGs without a display, with a "
      "manifest figures.json saying what each one shows and from where");
  command->add_option("-o,--output", options->output,
                      "Folder for the PNGs and figures.json, made if missing (docs/figures)");
  command->add_option("--size", options->size, "Image size in pixels, WIDTHxHEIGHT (800x600)");
  command->add_option("--worlds", options->worlds,
                      "The source tree's worlds/ folder (worlds, i.e. run from the repo root)");
  command->add_option("--models-root", options->models_root, "Folder holding models/")
      ->check(CLI::ExistingDirectory);
  return command;
}

void RunFiguresCommand(const FiguresCommandOptions& options, std::ostream& out) {
  RenderJob sized;
  ParseRenderSize(options.size, &sized);
  const fs::path folder(options.output);

  Json manifest{{"figures", Json::array()}};
  for (const PaperFigure& figure : PaperFigures()) {
    RenderJob job = figure.job;
    job.file = (fs::path(options.worlds) / figure.world).string();
    job.models_root = options.models_root;
    job.width = sized.width;
    job.height = sized.height;
    const RenderOutcome outcome = RunRenderJob(job);
    // Every figure says where it was seen from, or a test could not find anything in it.
    if (!outcome.snapshot.camera)
      throw InputError(
          InputLocation{job.file, 0, "camera"},
          figure.file + " needs a camera: the world has none and the figure sets none");
    if (manifest["figures"].empty()) MakeFolder(folder, options.output);
    render_offscreen::WritePng(outcome.image, folder / figure.file);
    manifest["figures"].push_back(ManifestEntry(figure, job, outcome));
    std::string line = (folder / figure.file).string() + ": " + figure.paper_figure + ", " +
                       Count(outcome.contacts, "contact", "contacts");
    if (outcome.quality)
      line += outcome.quality->force_closure ? ", epsilon " + Number(outcome.quality->epsilon)
                                             : ", not force closure";
    out << line << "\n" << std::flush;
  }
  io::WriteTextFileAtomically(folder / "figures.json", DumpDocument(manifest));
  out << (folder / "figures.json").string() << "\n" << std::flush;
}

}  // namespace graspsim::cli
