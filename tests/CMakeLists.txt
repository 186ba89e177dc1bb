find_package(GTest 1.10 REQUIRED)
include(GoogleTest)

# Tests read GraspIt!'s sample files from ../shared/samples/graspit beside the checkout (GPL data,
# never copied here); GRASPSIM_SAMPLES overrides the folder at run time. Tests skip without it.
get_filename_component(GRASPSIM_DEFAULT_SAMPLES "${PROJECT_SOURCE_DIR}/../shared/samples/graspit" ABSOLUTE)

add_library(graspsim_test_support INTERFACE)
# Unit tests may reach a layer's internal_*.h headers under src/.
target_include_directories(graspsim_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support
  ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(graspsim_test_support INTERFACE
  GRASPSIM_DEFAULT_SAMPLES="${GRASPSIM_DEFAULT_SAMPLES}"
  GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRASPSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(graspsim_test_support INTERFACE GTest::gtest_main)

# graspsim_add_test_suite(NAME DIR DEPS...): one executable of every *_test.cc in DIR.
function(graspsim_add_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE graspsim_test_support ${ARGN})
  graspsim_strict_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "DISPLAY=" DISCOVERY_TIMEOUT 120
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

graspsim_add_test_suite(common_tests unit/common graspsim::common)
graspsim_add_test_suite(math_tests unit/math graspsim::math)
graspsim_add_test_suite(geometry_tests unit/geometry graspsim::geometry)
graspsim_add_test_suite(multibody_tests unit/multibody graspsim::multibody)
graspsim_add_test_suite(collision_tests unit/collision graspsim::collision graspsim::io
  graspsim::io_inventor)
graspsim_add_test_suite(grasp_tests unit/grasp graspsim::grasp graspsim::motion graspsim::io)
graspsim_add_test_suite(motion_tests unit/motion graspsim::motion graspsim::io
  graspsim::io_inventor)
graspsim_add_test_suite(scene_tests unit/scene graspsim::scene graspsim::io graspsim::io_inventor)
graspsim_add_test_suite(io_tests unit/io graspsim::io graspsim::io_inventor)
graspsim_add_test_suite(io_inventor_tests unit/io_inventor graspsim::io_inventor)
if(GRASPSIM_BUILD_GUI)
  # Offscreen rendering; links OSMesa (and its glXGetProcAddress shim), so no GLX here.
  graspsim_add_test_suite(render_tests unit/render graspsim::render_offscreen
    graspsim::render_coin)
endif()
graspsim_add_test_suite(tools_tests unit/tools graspsim_modelgen)
graspsim_add_test_suite(property_tests property graspsim::core)
graspsim_add_test_suite(regression_tests regression graspsim::core graspsim::io_inventor)
graspsim_add_test_suite(integration_tests integration graspsim::core graspsim::io_inventor)

# The CLI tests (integration/cli_*_test.cc) run the real graspsim-cli and parse its JSON.
if(TARGET integration_tests)
  target_compile_definitions(integration_tests
    PRIVATE GRASPSIM_CLI_PATH="$<TARGET_FILE:graspsim-cli>")
  target_link_libraries(integration_tests PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(integration_tests graspsim-cli)
  # The render tests read the CLI's PNGs back (render_offscreen brings OSMesa: no GLX here).
  if(TARGET graspsim::render_offscreen)
    target_link_libraries(integration_tests PRIVATE graspsim::render_offscreen)
    target_compile_definitions(integration_tests PRIVATE GRASPSIM_TEST_RENDERER=1)
  endif()
endif()

add_subdirectory(hygiene)
add_subdirectory(install)

# The committed models/ and worlds/ are exactly what the generator makes.
add_test(NAME ModelGenerator.CommittedFilesMatch
  COMMAND graspsim-modelgen --check --root ${PROJECT_SOURCE_DIR})
