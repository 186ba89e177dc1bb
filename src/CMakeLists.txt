graspsim_add_layer(common SOURCES common/error.cc)
graspsim_add_layer(math SOURCES math/rigid_transform.cc PUBLIC_DEPS graspsim::common Eigen3::Eigen)
graspsim_add_layer(geometry
  SOURCES geometry/triangle_mesh.cc geometry/mass_properties.cc geometry/primitive_meshes.cc
          geometry/internal_mesh_checks.cc
  PUBLIC_DEPS graspsim::math)
graspsim_add_layer(multibody
  SOURCES multibody/material.cc multibody/robot.cc multibody/world.cc multibody/jacobian.cc
          multibody/inverse_kinematics.cc multibody/internal_damped_least_squares.cc
          multibody/platform_kinematics.cc multibody/puma560_ik.cc multibody/ik_solver_registry.cc
  PUBLIC_DEPS graspsim::geometry)
graspsim_add_layer(io
  SOURCES io/mesh_reader_registry.cc io/off_reader.cc io/assimp_reader.cc
          io/xml_document.cc io/dof_expression.cc io/transform_text.cc io/models_root.cc
          io/body_file.cc io/robot_file.cc io/world_file.cc io/world_writer.cc
          io/legacy_files.cc io/file_kind.cc io/mesh_writer.cc
  PUBLIC_DEPS graspsim::multibody
  PRIVATE_DEPS pugixml::pugixml assimp::assimp)

find_package(fcl 0.7 REQUIRED)
graspsim_add_layer(collision
  SOURCES collision/collision_model.cc collision/queries.cc collision/contacts.cc
          collision/distance_bound.cc collision/advance_bound.cc
          collision/contact_features.cc collision/contact_reduction.cc
  PUBLIC_DEPS graspsim::multibody
  PRIVATE_DEPS fcl)

find_package(Qhull 8 REQUIRED)
# COIN-OR Clp (grasp force optimisation, docs/adr/0006): Debian ships pkg-config files only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(Clp REQUIRED IMPORTED_TARGET clp)
graspsim_add_layer(grasp
  SOURCES grasp/contact_wrenches.cc grasp/object_grasp.cc grasp/wrench_space.cc
          grasp/grasp_quality.cc grasp/convex_hull.cc grasp/grasp_map.cc grasp/grasp_forces.cc
          grasp/manipulability.cc grasp/epsilon_search.cc
          grasp/wrench_projection.cc grasp/halfspace_intersection.cc grasp/chebyshev_centre.cc
          grasp/task_wrench_space.cc grasp/friction_ellipsoid.cc grasp/soft_finger.cc
  PUBLIC_DEPS graspsim::collision
  PRIVATE_DEPS Qhull::qhullcpp PkgConfig::Clp)

find_package(Threads REQUIRED)
graspsim_add_layer(motion
  SOURCES motion/scene.cc motion/advancement.cc motion/body_motion.cc motion/dof_motion.cc
          motion/grasp_trial.cc motion/trial_grasp_kinematics.cc motion/reachability.cc
  PUBLIC_DEPS graspsim::grasp
  PRIVATE_DEPS Threads::Threads)

graspsim_add_layer(scene SOURCES scene/scene_builder.cc PUBLIC_DEPS graspsim::motion)

# The headless core: public dependency Eigen only.
add_library(graspsim_core INTERFACE)
add_library(graspsim::core ALIAS graspsim_core)
set_target_properties(graspsim_core PROPERTIES EXPORT_NAME core)
target_link_libraries(graspsim_core INTERFACE graspsim::io graspsim::scene graspsim::motion graspsim::grasp graspsim::collision graspsim::multibody graspsim::geometry
  graspsim::math graspsim::common)
install(TARGETS graspsim_core EXPORT GraspSimTargets)

graspsim_add_layer(io_inventor SOURCES io_inventor/inventor_reader.cc
  PUBLIC_DEPS graspsim::io PRIVATE_DEPS Coin::Coin)

if(GRASPSIM_BUILD_GUI)
  add_subdirectory(render_coin)
  add_subdirectory(render_offscreen)
endif()

add_subdirectory(apps)
add_subdirectory(tools)
