# graspsim-cli: the headless command-line app (docs/cli.md). main() stays thin; each subcommand
# lives in its own file.
add_executable(graspsim-cli
  graspsim_cli.cc
  info_command.cc
  export_command.cc
  batch_command.cc
  batch_output.cc
  batch_progress.cc
  poses_file.cc
  grasp_command.cc
  grasp_output.cc
  grasp_forces_report.cc
  grasp_setup.cc
  trial_json.cc
  trial_quality.cc
  quality_command.cc
  reach_command.cc
  reach_output.cc
  quality_json.cc
  projection_output.cc
  contacts_file.cc
  json_input.cc
  trial_report.cc
  info_report.cc
  input_files.cc
  json_output.cc
  text_output.cc
  text_units.cc
  json_values.cc)
target_link_libraries(graspsim-cli PRIVATE graspsim::core graspsim::io_inventor CLI11::CLI11
  nlohmann_json::nlohmann_json)
# `render` and `figures` draw through OSMesa; a build without the renderers leaves them out.
if(TARGET graspsim::render_offscreen)
  target_sources(graspsim-cli PRIVATE render_job.cc render_command.cc paper_figures.cc
    figures_command.cc)
  target_link_libraries(graspsim-cli PRIVATE graspsim::render_offscreen)
  target_compile_definitions(graspsim-cli PRIVATE GRASPSIM_HAS_RENDERER=1)
  # `cmake --build build --target figures`: the paper's figures into docs/figures/, the same as
  # `build/src/apps/graspsim-cli figures -o docs/figures` from the repo root. Not built by
  # default: it rewrites committed files.
  add_custom_target(figures
    COMMAND graspsim-cli figures -o docs/figures --worlds worlds
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Regenerating the paper's figures in docs/figures/"
    VERBATIM)
endif()
target_compile_definitions(graspsim-cli PRIVATE GRASPSIM_VERSION="${PROJECT_VERSION}")
graspsim_strict_warnings(graspsim-cli)
install(TARGETS graspsim-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
