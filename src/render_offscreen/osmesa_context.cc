#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <Inventor/C/glue/gl.h>
#include <Inventor/SoDB.h>
#include <Inventor/errors/SoDebugError.h>

#include "render_offscreen/internal_osmesa_context.h"
#include "render_offscreen/internal_osmesa_shim.h"

namespace graspsim::render_offscreen {
namespace {

std::mutex diagnostic_mutex;
std::string last_diagnostic;

void SetDiagnostic(std::string message) {
  std::lock_guard<std::mutex> lock(diagnostic_mutex);
  last_diagnostic = std::move(message);
}

struct OsmesaOffscreen {
  // Coin 4.0 (built with GLX) casts this pointer to its private glxglue_contextdata in
  // cc_glglue_context_max_dimensions() and reads a field at offset 64: keep it zero.
  unsigned char coin_glx_pad[128] = {};
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;
  unsigned width = 0, height = 0;
};

void* CreateOffscreen(unsigned int width, unsigned int height) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) {
    SetDiagnostic("OSMesaCreateContextAttribs failed for a " + std::to_string(width) + "x" +
                  std::to_string(height) + " RGBA context (24-bit depth, 8-bit stencil)");
    return nullptr;
  }
  auto* offscreen = new OsmesaOffscreen;
  offscreen->context = context;
  offscreen->width = width;
  offscreen->height = height;
  offscreen->buffer.resize(4 * static_cast<std::size_t>(width) * height);
  return offscreen;
}

SbBool MakeCurrent(void* data) {
  auto* offscreen = static_cast<OsmesaOffscreen*>(data);
  if (!offscreen) return FALSE;
  if (OSMesaMakeCurrent(offscreen->context, offscreen->buffer.data(), GL_UNSIGNED_BYTE,
                        static_cast<GLsizei>(offscreen->width),
                        static_cast<GLsizei>(offscreen->height))) {
    return TRUE;
  }
  SetDiagnostic("OSMesaMakeCurrent failed");
  return FALSE;
}

// Nothing to restore: headless processes have no other context.
void ReinstatePrevious(void*) {}

void Destruct(void* data) {
  auto* offscreen = static_cast<OsmesaOffscreen*>(data);
  if (!offscreen) return;
  OSMesaDestroyContext(offscreen->context);
  delete offscreen;
}

cc_glglue_offscreen_cb_functions offscreen_functions = {CreateOffscreen, MakeCurrent,
                                                        ReinstatePrevious, Destruct};

SoErrorCB* previous_handler = nullptr;
void* previous_handler_data = nullptr;

void FilterCoinMessages(const SoError* error, void*) {
  const SbString& message = error->getDebugString();
  // Coin asks GLX whether a context is direct on every render; ours is not a GLX context.
  if (std::strstr(message.getString(), "glxglue_isdirect") != nullptr) return;
  SetDiagnostic(message.getString());
  if (previous_handler) previous_handler(error, previous_handler_data);
}

// Empty when GL calls reach OSMesa, else what is wrong and how to fix it.
std::string CheckSymbolLookup() {
  void* process = dlopen(nullptr, RTLD_LAZY);
  using GetProcAddress = void (*(*)(const unsigned char*))();
  const auto lookup = reinterpret_cast<GetProcAddress>(dlsym(process, "glXGetProcAddress"));
  const bool shim_first =
      lookup && reinterpret_cast<void*>(
                    lookup(reinterpret_cast<const unsigned char*>(GRASPSIM_OSMESA_SHIM_PROBE))) ==
                    reinterpret_cast<void*>(&graspsim_osmesa_shim_anchor);
  if (!shim_first) {
    return "the process's glXGetProcAddress is not GraspSim's OSMesa shim, so Coin would get GL "
           "functions that do nothing: link the executable against graspsim::render_offscreen "
           "(which brings libgraspsim_osmesa_shim.so as a direct dependency) and nothing that "
           "defines glXGetProcAddress before it";
  }
  Dl_info info{};
  void* gl_get_string = dlsym(process, "glGetString");
  if (!gl_get_string || !dladdr(gl_get_string, &info) || !info.dli_fname ||
      std::strstr(info.dli_fname, "OSMesa") == nullptr) {
    return std::string("glGetString resolves to ") + (info.dli_fname ? info.dli_fname : "nothing") +
           " rather than libOSMesa: link OSMesa before Coin and never OpenGL::GL before OSMesa";
  }
  return "";
}

}  // namespace

void EnsureOsmesaForCoin() {
  static std::once_flag once;
  static std::string problem;
  std::call_once(once, [] {
    // The anchor call keeps the shim's DT_NEEDED entry in every executable linking this layer.
    if (graspsim_osmesa_shim_anchor() != 1) problem = "the OSMesa shim library is broken";
    SoDB::init();
    cc_glglue_context_set_offscreen_cb_functions(&offscreen_functions);
    previous_handler = SoDebugError::getHandlerCallback();
    previous_handler_data = SoDebugError::getHandlerData();
    SoDebugError::setHandlerCallback(FilterCoinMessages, nullptr);
    if (problem.empty()) problem = CheckSymbolLookup();
  });
  if (!problem.empty()) throw std::runtime_error("offscreen rendering unavailable: " + problem);
}

std::string LastRenderDiagnostic() {
  std::lock_guard<std::mutex> lock(diagnostic_mutex);
  return last_diagnostic;
}

}  // namespace graspsim::render_offscreen
