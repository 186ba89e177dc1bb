# Headless rendering through OSMesa (stack-notes §4, docs/adr/0007). Only for binaries that never
# open a GLX window: the shim below hands OSMesa's GL entry points to Coin.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

# Coin looks GL>1.1 functions up with dlsym(process, "glXGetProcAddress"); GLVND's answer is a
# no-op without a GLX context, so VBO meshes silently vanish. This SHARED library interposes that
# lookup. It must be a direct DT_NEEDED of the executable, ahead of libGLX: render_offscreen
# references its anchor symbol, so every executable that links render_offscreen (statically)
# keeps it despite --as-needed.
add_library(graspsim_osmesa_shim SHARED osmesa_glx_shim.cc)
add_library(graspsim::osmesa_shim ALIAS graspsim_osmesa_shim)
set_target_properties(graspsim_osmesa_shim PROPERTIES EXPORT_NAME osmesa_shim
  OUTPUT_NAME graspsim_osmesa_shim)
target_include_directories(graspsim_osmesa_shim PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(graspsim_osmesa_shim PRIVATE PkgConfig::OSMESA ${CMAKE_DL_LIBS})
graspsim_strict_warnings(graspsim_osmesa_shim)
install(TARGETS graspsim_osmesa_shim EXPORT GraspSimTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# Link order matters: OSMesa's gl* must win over GLVND's libOpenGL (only libCoin's NEEDED), so
# OSMesa comes before Coin and nothing here names OpenGL::GL.
graspsim_add_layer(render_offscreen
  SOURCES offscreen_renderer.cc osmesa_context.cc inset_layout.cc png_file.cc image.cc
  PUBLIC_DEPS graspsim::common graspsim::geometry
  PRIVATE_DEPS graspsim::osmesa_shim PkgConfig::OSMESA graspsim::render_coin Coin::Coin PNG::PNG
               ${CMAKE_DL_LIBS})
