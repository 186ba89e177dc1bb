// Making a SceneSnapshot from a motion scene and its state (architecture §3.6, "drawing from
// plain data"): the bodies where the state puts them, friction cones at the contacts (reference
// §5.3), and on request a grasp's analysis (§7.3–7.4): the worst-case disturbance wrench at the
// object, the wrench-space projections and ε, v as text. Only plain data goes out; whatever
// draws it (Coin, offscreen, a test) needs nothing of the core's internals.
#pragma once

#include <string_view>
#include <vector>

#include "graspsim/grasp/grasp_quality.h"
#include "graspsim/grasp/wrench_projection.h"
#include "graspsim/math/rigid_transform.h"
#include "graspsim/motion/scene.h"
#include "graspsim/scene/scene_snapshot.h"

namespace graspsim::scene {

struct SnapshotOptions {
  /// Graspable bodies are drawn see-through so the contacts on their far side stay visible.
  float graspable_opacity = 0.6f;
  bool friction_cones = true;  ///< friction cones at the state's contacts
  double cone_height = 0.02;   ///< m: GraspIt!'s Body::CONE_HEIGHT (reference §5.3)
  Colour cone_colour = ConeItem{}.colour;
};

/// A fixed colour per GraspIt! material (metal, plastic, wood, rubber, glass, stone,
/// frictionless), opaque; grey for a name it does not know (a world may add materials).
Colour MaterialColour(std::string_view material);

/// One MeshItem per collision body of `scene` (in collision-body order, named as the collision
/// model names them) at `state.X_WBody`, coloured by its material, graspable world bodies at
/// options.graspable_opacity. With options.friction_cones, one ConeItem per touching point: the
/// state holds both sides of every pair, and the cone goes on the graspable body's side (that is
/// the object being grasped) or, when neither or both are graspable, on the lower-numbered body;
/// apex at the point on that body, axis along the normal out of it, half-angle atan(µs). The
/// world's camera when it has one, else none (the renderer frames everything).
/// Preconditions: `state` belongs to `scene` (sizes match; out_of_range otherwise).
SceneSnapshot BuildSceneSnapshot(const motion::Scene& scene, const motion::SceneState& state,
                                 const SnapshotOptions& options = {});

struct GraspDrawingOptions {
  Colour wrench_colour{0.6f, 0.0f, 0.8f, 1.0f};  ///< purple, as issue 7 asks
  /// Arrow length (m) of a unit wrench part; 0: the object's max radius. The wrench space
  /// measures torques over the max radius, so a unit wrench drawn at that scale reaches the
  /// object's farthest point whatever its size, as GraspIt! scales its projections.
  double arrow_length_per_unit = 0;
  double shaft_radius = 0.002;  ///< m
  int significant_digits = 4;   ///< of ε and v in the text overlay
};

/// Adds what `quality` and `projections` say about the grasp of world body `object` (an index
/// into the world's bodies, as motion::RunGraspTrial takes it) to `snapshot`:
/// - the worst-case disturbance wrench (quality.worst_wrench, in the object's body frame B as
///   grasp::ObjectGraspFromContacts builds the grasp) as two purple arrows with their tail at
///   the object's centre of mass: "worst-case force" along the force part and "worst-case
///   torque" (torque = true) along the torque part, each as long as its part's norm times
///   options.arrow_length_per_unit. None without force closure (there is no "least resisted"
///   direction then) and none for a zero part;
/// - text lines "ε = …" (or "not force closure") and "v = …" when the volume is known;
/// - one HullItem per projection, in order, vertices in the wrench space's units: the title
///   names the fixed coordinates ("force space (tx = 0, ty = 0, tz = 0)"), the axes the free
///   ones, the faces fanned into triangles counter-clockwise from outside. An empty projection
///   is kept, with no triangles and its problem in the title, so that hull i stays projection i
///   and the viewer can say why a window is blank.
/// Throws std::out_of_range for a bad object index, InputError when there are arrows to draw,
/// options.arrow_length_per_unit is 0 and the object has no positive max radius.
void AddGraspDrawing(const motion::Scene& scene, const motion::SceneState& state, int object,
                     const grasp::GraspQuality& quality,
                     const std::vector<grasp::WrenchProjection>& projections,
                     SceneSnapshot* snapshot, const GraspDrawingOptions& options = {});

/// A force acting at a point, world frame, SI: what dynamics will report per contact.
struct PointForce {
  math::Vector3 p_W = math::Vector3::Zero();  ///< m
  math::Vector3 f_W = math::Vector3::Zero();  ///< N
};

/// One force arrow per non-zero force: tail at the point, along the force, `metres_per_newton`
/// × |f| long (> 0, else InputError). Names are "contact force i", i the index in `forces`.
std::vector<ArrowItem> MakeContactForceArrows(const std::vector<PointForce>& forces,
                                              double metres_per_newton,
                                              const Colour& colour = {0.0f, 0.8f, 0.0f, 1.0f});

/// The label of wrench coordinate i (0–5, else std::out_of_range): "fx", "fy", "fz", "tx", "ty",
/// "tz".
std::string_view WrenchAxisName(int i);

}  // namespace graspsim::scene
