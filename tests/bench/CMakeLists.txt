# Google Benchmark programs: built by default, never run by ctest. See docs/performance.md.
find_package(benchmark REQUIRED)
get_filename_component(GRASPSIM_BENCH_SAMPLES "${PROJECT_SOURCE_DIR}/../shared/samples/graspit" ABSOLUTE)

function(graspsim_add_benchmark name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE GRASPSIM_BENCH_SAMPLES="${GRASPSIM_BENCH_SAMPLES}"
    GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  graspsim_strict_warnings(${name})
endfunction()

graspsim_add_benchmark(bench_kinematics graspsim::core graspsim::io_inventor)
graspsim_add_benchmark(bench_geometry graspsim::geometry)
graspsim_add_benchmark(bench_loading graspsim::core graspsim::io_inventor)
graspsim_add_benchmark(bench_collision graspsim::core)
graspsim_add_benchmark(bench_grasp graspsim::core)
graspsim_add_benchmark(bench_contacts graspsim::core)
find_package(Qhull 8 REQUIRED)
graspsim_add_benchmark(bench_grasp_quality graspsim::grasp Qhull::qhullcpp)
target_include_directories(bench_grasp_quality PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
if(GRASPSIM_BUILD_GUI)
  graspsim_add_benchmark(bench_render graspsim::core graspsim::io_inventor
    graspsim::render_offscreen)
endif()
